// Power spectral density by Welch's method and the spectral peak of the low-frequency
// oscillation (docs/PHYSICS.md section 4, "Low-frequency oscillations").
//
// Convention (one-sided, angular frequency):
//   omega_k = k d_omega, d_omega = 2 pi / (M dt), k = 0 .. floor(M/2), M = samples per segment.
//   S(omega_k) = (1/K) sum_segments c_k dt |X_k|^2 / (2 pi sum_n w_n^2),
//     X_k = sum_n w_n (x_n - xbar) exp(-2 pi i k n / M), w_n = (1 - cos(2 pi n / M)) / 2
//     (the periodic Hann window, n = 0 .. M-1),
//     xbar = the mean of the whole series (not of each segment), c_k = 2 except c_0 = 1 and,
//     for even M, c_{M/2} = 1.
//   Units: [x]^2 per unit angular frequency, i.e. [x]^2 [time] / [rad]; for z_cm that is
//   d_1^2 sqrt(d_1/g).
//   Parseval (exact): sum_k S(omega_k) d_omega = (1/K) sum_segments sum_n w_n^2 (x_n - xbar)^2 /
//   sum_n w_n^2, the Hann-weighted mean square averaged over segments, which for a stationary
//   series estimates the variance. So the PSD integrates to the variance over omega (not f):
//   S_omega = S_f / (2 pi).
// Segments of M samples overlap by 50% (hop floor(M/2)); K = floor((n - M) / hop) + 1; samples
// after the last whole segment are not used.
#pragma once
#include <cstddef>
#include <span>
#include <vector>

namespace analysis {

struct Spectrum {
  double dt = 0;                    // sampling interval of the series
  double d_omega = 0;               // bin spacing 2 pi / (M dt)
  std::size_t segment_samples = 0;  // M
  std::size_t segments = 0;         // K
  std::vector<double> omega;        // omega_k = k d_omega, k = 0 .. floor(M/2)
  std::vector<double> psd;          // S(omega_k), convention above
};

// Welch PSD of x (sampled every dt) with Hann-windowed segments of M samples, 50% overlap.
// Uses FFTW (double, FFTW_ESTIMATE: the same input gives bit-identical output).
// Throws std::invalid_argument when M < 4, x.size() < M, dt <= 0 or a sample is not finite.
Spectrum welch_psd(std::span<const double> x, double dt, std::size_t segment_samples);

// The low-frequency peak of a spectrum.
struct Peak {
  double omega0 = 0;          // peak position, interpolated between bins
  double psd_peak = 0;        // interpolated peak height
  double fwhm = 0;            // full width at half of psd_peak (NaN when no crossing was found)
  double Q = 0;               // omega0 / fwhm
  double omega_left = 0;      // left half-maximum crossing (NaN when not found)
  double omega_right = 0;     // right half-maximum crossing (NaN when not found)
  std::size_t bin = 0;        // the chosen bin (see find_peak)
  std::size_t fit_bins = 0;   // bins used for the interpolation (3 or more)
  bool resolved = false;      // a peak in the upper half of the band's spectrum (see find_peak)
  bool interpolated = false;  // false: the parabola was unusable, omega0 = bin centre
};

// The spectral peak in the band omega_lo <= omega_k <= omega_hi. Bins 0 and 1 never count: the
// DC bin is emptied by the mean removal, and any drift slower than one segment leaks through the
// Hann main lobe into bins 0 and 1 (a quarter of its power into bin 1, none into bin 2). Among
// the band's bins k >= 2, let top be the highest; the peak is the highest local maximum
// (S_k >= S_{k-1}, S_k >= S_{k+1}; neighbours outside the band count), and it is resolved when
// S_k >= S_top / 2, i.e. it reaches the upper half of the band's spectrum. Otherwise (e.g. the
// band's maximum sits on a slope at its edge, the only local maxima are small bumps far below)
// the reported bin is top, with resolved = false. A band with no bin k >= 2 reports its bin 1.
// Sub-bin interpolation: a least-squares parabola in ln S over the contiguous bins around the
// maximum with S >= S_max / 2 (down to bin 2), and never fewer than the three bins k-1, k, k+1. Why
// ln S: the Hann window's main lobe is close to a Gaussian, so for a pure tone the three-point
// log-parabola is biased by at most 0.016 bins (a parabola in S itself: 0.115 bins), and a
// Gaussian peak is fitted exactly; for a peak resolved by many bins the fit over its upper half
// averages the bin noise instead of trusting three noisy bins.
// FWHM: walking outward from the peak bin, the first bins below psd_peak / 2 on each side
// (down to bin 1, up to the last bin), each crossing interpolated linearly between that bin and
// its inner neighbour. When only one side crosses, fwhm = twice that half width; when neither,
// fwhm and Q are NaN. Note that the measured FWHM includes the Hann resolution, about
// 1.44 d_omega for a pure tone.
// Throws std::invalid_argument when the band holds no bin.
Peak find_peak(const Spectrum& spec, double omega_lo, double omega_hi);

}  // namespace analysis
