#include "analysis/spectrum.h"

#include <fftw3.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>

namespace analysis {

namespace {

// FFTW buffers and plan, released on every path.
class RealFft {
 public:
  explicit RealFft(std::size_t n)
      : n_(n),
        in_(fftw_alloc_real(n)),
        out_(fftw_alloc_complex(n / 2 + 1)),
        plan_(fftw_plan_dft_r2c_1d(static_cast<int>(n), in_, out_, FFTW_ESTIMATE)) {
    if (!in_ || !out_ || !plan_) throw std::runtime_error("FFTW: cannot plan a transform");
  }
  ~RealFft() {
    if (plan_) fftw_destroy_plan(plan_);
    fftw_free(in_);
    fftw_free(out_);
  }
  RealFft(const RealFft&) = delete;
  RealFft& operator=(const RealFft&) = delete;

  double* in() { return in_; }
  // |X_k|^2 of the last execute(), k = 0 .. n/2.
  double power(std::size_t k) const { return out_[k][0] * out_[k][0] + out_[k][1] * out_[k][1]; }
  void execute() { fftw_execute(plan_); }
  std::size_t size() const { return n_; }

 private:
  std::size_t n_;
  double* in_;
  fftw_complex* out_;
  fftw_plan plan_;
};

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

}  // namespace

Spectrum welch_psd(std::span<const double> x, double dt, std::size_t segment_samples) {
  const std::size_t M = segment_samples;
  if (M < 4)
    throw std::invalid_argument("welch_psd: segment of " + std::to_string(M) +
                                " samples; need at least 4");
  if (!(dt > 0) || !std::isfinite(dt))
    throw std::invalid_argument("welch_psd: sampling interval " + std::to_string(dt) +
                                " must be > 0");
  if (x.size() < M)
    throw std::invalid_argument("welch_psd: " + std::to_string(x.size()) +
                                " samples, fewer than one segment of " + std::to_string(M));
  double xbar = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]))
      throw std::invalid_argument("welch_psd: sample " + std::to_string(i) + " is not finite");
    xbar += x[i];
  }
  xbar /= static_cast<double>(x.size());

  std::vector<double> w(M);
  double w2 = 0;
  for (std::size_t n = 0; n < M; ++n) {
    w[n] =
        0.5 *
        (1.0 - std::cos(2.0 * std::numbers::pi * static_cast<double>(n) / static_cast<double>(M)));
    w2 += w[n] * w[n];
  }

  const std::size_t hop = M / 2;
  const std::size_t K = (x.size() - M) / hop + 1;
  const std::size_t nbins = M / 2 + 1;
  Spectrum s;
  s.dt = dt;
  s.segment_samples = M;
  s.segments = K;
  s.d_omega = 2.0 * std::numbers::pi / (static_cast<double>(M) * dt);
  s.omega.resize(nbins);
  s.psd.assign(nbins, 0.0);
  for (std::size_t k = 0; k < nbins; ++k) s.omega[k] = static_cast<double>(k) * s.d_omega;

  RealFft fft(M);
  for (std::size_t seg = 0; seg < K; ++seg) {
    const std::size_t start = seg * hop;
    for (std::size_t n = 0; n < M; ++n) fft.in()[n] = w[n] * (x[start + n] - xbar);
    fft.execute();
    for (std::size_t k = 0; k < nbins; ++k) s.psd[k] += fft.power(k);
  }
  const double norm = dt / (2.0 * std::numbers::pi * w2 * static_cast<double>(K));
  for (std::size_t k = 0; k < nbins; ++k) {
    const bool single = (k == 0) || (M % 2 == 0 && k == M / 2);
    s.psd[k] *= norm * (single ? 1.0 : 2.0);
  }
  return s;
}

namespace {

// Vertex of the least-squares parabola in ln S over bins [first, last]; false when the
// parabola does not open downward or its vertex leaves the fitted range.
bool log_parabola_vertex(const Spectrum& s, std::size_t first, std::size_t last, std::size_t centre,
                         double* vertex_bin, double* ln_peak) {
  const auto n = static_cast<Eigen::Index>(last - first + 1);
  Eigen::MatrixXd A(n, 3);
  Eigen::VectorXd y(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::size_t k = first + static_cast<std::size_t>(i);
    if (!(s.psd[k] > 0)) return false;
    const double u = static_cast<double>(k) - static_cast<double>(centre);
    A(i, 0) = 1;
    A(i, 1) = u;
    A(i, 2) = u * u;
    y(i) = std::log(s.psd[k]);
  }
  const Eigen::Vector3d c = A.colPivHouseholderQr().solve(y);
  if (!(c(2) < 0)) return false;
  const double u0 = -c(1) / (2 * c(2));
  if (!(u0 >= static_cast<double>(first) - static_cast<double>(centre)) ||
      !(u0 <= static_cast<double>(last) - static_cast<double>(centre)))
    return false;
  *vertex_bin = static_cast<double>(centre) + u0;
  *ln_peak = c(0) + c(1) * u0 + c(2) * u0 * u0;
  return true;
}

}  // namespace

Peak find_peak(const Spectrum& s, double omega_lo, double omega_hi) {
  const std::size_t nb = s.psd.size();
  std::size_t k_lo = nb, k_hi = 0;
  for (std::size_t k = 1; k < nb; ++k) {
    if (s.omega[k] >= omega_lo && s.omega[k] <= omega_hi) {
      k_lo = std::min(k_lo, k);
      k_hi = std::max(k_hi, k);
    }
  }
  if (k_lo > k_hi)
    throw std::invalid_argument("find_peak: no frequency bin in [" + std::to_string(omega_lo) +
                                ", " + std::to_string(omega_hi) + "] (bin spacing " +
                                std::to_string(s.d_omega) + ")");
  Peak p;
  // Bins k >= 2 only: the highest (top) and the highest local maximum (best).
  std::size_t top = nb, best = nb;
  for (std::size_t j = std::max<std::size_t>(k_lo, 2); j <= k_hi; ++j) {
    if (top == nb || s.psd[j] > s.psd[top]) top = j;
    const bool is_max = s.psd[j] >= s.psd[j - 1] && (j + 1 >= nb || s.psd[j] >= s.psd[j + 1]);
    if (is_max && (best == nb || s.psd[j] > s.psd[best])) best = j;
  }
  if (top == nb) top = k_lo;  // the band holds bin 1 only
  p.resolved = best != nb && s.psd[best] >= 0.5 * s.psd[top];
  const std::size_t k = p.resolved ? best : top;
  p.bin = k;

  // Interpolation window: contiguous bins with S >= S_k / 2, grown down to bin 2 at most, and
  // at least k-1 .. k+1 (never bin 0).
  const double half_bin = 0.5 * s.psd[k];
  std::size_t first = k, last = k;
  while (first > 2 && s.psd[first - 1] >= half_bin) --first;
  while (last + 1 < nb && s.psd[last + 1] >= half_bin) ++last;
  if (first == k && k > 1) first = k - 1;
  if (last == k && k + 1 < nb) last = k + 1;
  p.fit_bins = last - first + 1;
  double vertex = static_cast<double>(k), ln_peak = std::log(s.psd[k]);
  p.interpolated = p.fit_bins >= 3 && log_parabola_vertex(s, first, last, k, &vertex, &ln_peak);
  // A vertex more than twice the highest bin would put that bin below half maximum: distrust.
  if (p.interpolated && ln_peak > std::log(2 * s.psd[k])) p.interpolated = false;
  if (!p.interpolated) {
    vertex = static_cast<double>(k);
    ln_peak = std::log(s.psd[k]);
  }
  p.omega0 = vertex * s.d_omega;
  p.psd_peak = std::exp(ln_peak);

  // Half-maximum crossings, linear interpolation between the first bin below and its inner
  // neighbour.
  const double half = 0.5 * p.psd_peak;
  p.omega_left = nan;
  p.omega_right = nan;
  for (std::size_t j = k; j >= 2; --j) {
    if (s.psd[j - 1] < half) {
      const double f = (s.psd[j] - half) / (s.psd[j] - s.psd[j - 1]);
      p.omega_left = s.omega[j] - f * s.d_omega;
      break;
    }
  }
  for (std::size_t j = k; j + 1 < nb; ++j) {
    if (s.psd[j + 1] < half) {
      const double f = (s.psd[j] - half) / (s.psd[j] - s.psd[j + 1]);
      p.omega_right = s.omega[j] + f * s.d_omega;
      break;
    }
  }
  const bool has_l = std::isfinite(p.omega_left), has_r = std::isfinite(p.omega_right);
  if (has_l && has_r)
    p.fwhm = p.omega_right - p.omega_left;
  else if (has_l)
    p.fwhm = 2 * (p.omega0 - p.omega_left);
  else if (has_r)
    p.fwhm = 2 * (p.omega_right - p.omega0);
  else
    p.fwhm = nan;
  p.Q = p.omega0 / p.fwhm;
  return p;
}

}  // namespace analysis
