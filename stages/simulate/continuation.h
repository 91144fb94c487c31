// simulate's continuations (docs/HOWTO.md, "Continue and branch"): the RUN.json as this run
// reads it (with --t-meas), and the finished run that --extend continues, checked against it.
#pragma once
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/number_text.h"
#include "io/atomic_file.h"
#include "io/errors.h"
#include "io/json_reader.h"
#include "io/params.h"
#include "io/run_h5.h"

namespace simulate {

namespace fs = std::filesystem;

// The RUN.json of this run: its parameters and the text kept in RUN.h5 (attribute run_json).
struct RunInput {
  io::RunFile run;
  std::string text;
};

// `params_file` as read; with t_meas > 0 its run.t_meas replaced by t_meas (the text is then the
// JSON written anew, the same for every run given the same file and value).
inline RunInput read_run_input(const std::string& params_file, double t_meas) {
  if (t_meas <= 0) {
    std::ifstream in(params_file, std::ios::binary);
    return {io::read_run_file(params_file), std::string(std::istreambuf_iterator<char>(in), {})};
  }
  auto j = io::parse_json_file(params_file);
  if (j.is_object() && j.contains("run") && j["run"].is_object()) j["run"]["t_meas"] = t_meas;
  return {io::parse_run_json(j, params_file + " (with --t-meas)"), j.dump(2) + "\n"};
}

// The first key (as "a.b.c") whose value differs between a and b, or "" if none does.
inline std::string first_difference(const nlohmann::json& a, const nlohmann::json& b,
                                    const std::string& path = "") {
  if (!a.is_object() || !b.is_object()) return a == b ? "" : path;
  for (const auto* side : {&a, &b})
    for (const auto& [key, value] : side->items()) {
      const auto sub = path.empty() ? key : path + "." + key;
      if (!a.contains(key) || !b.contains(key)) return sub;
      if (const auto d = first_difference(a[key], b[key], sub); !d.empty()) return d;
    }
  return "";
}

inline const nlohmann::json& at_path(const nlohmann::json& j, const std::string& path) {
  static const nlohmann::json missing = "(absent)";
  const nlohmann::json* p = &j;
  for (std::size_t b = 0; b <= path.size();) {
    const auto e = std::min(path.find('.', b), path.size());
    const auto key = path.substr(b, e - b);
    if (!p->is_object() || !p->contains(key)) return missing;
    p = &(*p)[key];
    b = e + 1;
  }
  return *p;
}

// The finished run that --extend continues: its RUN.h5 and RUN.json, and its final state (the
// engine's state at t_end, Simulation::final_state, kept beside it as <RUN.h5>.final).
struct DoneRun {
  core::RunRecord record;  // all of its RUN.h5
  io::RunFile run;
  std::vector<char> final_state;
};

inline std::string final_state_path(const std::string& out_file) {
  return out_file + ".final";
}

// Checks that `out_file` is a finished run of the same RUN.json but for a shorter run.t_meas
// (the free-form provenance may differ), and reads its final state; InputError otherwise.
inline DoneRun read_done_run(const RunInput& input, const std::string& params_file,
                             const std::string& out_file) {
  if (!fs::exists(out_file))
    throw io::InputError(out_file + ": no such file: --extend continues a finished run" +
                         (fs::exists(out_file + ".ckpt")
                              ? std::string(" (this one is not finished: only its checkpoint ") +
                                    out_file + ".ckpt exists; complete it with --resume)"
                              : std::string(" (run it first)")));
  DoneRun done;
  done.record = io::read_run_h5(out_file);
  done.run = io::run_file_of(done.record, out_file);
  auto mine = io::to_json(input.run), theirs = io::to_json(done.run);
  for (auto* j : {&mine, &theirs}) {
    j->erase("provenance");
    (*j)["run"].erase("t_meas");
  }
  if (const auto key = first_difference(mine, theirs); !key.empty())
    throw io::InputError(params_file + ": key " + key + ": " + at_path(mine, key).dump() +
                         " differs from " + at_path(theirs, key).dump() + " in " + out_file +
                         " (attribute run_json): --extend continues the same run to a longer "
                         "run.t_meas, every other key must stay");
  const double t_new = input.run.params.run.t_meas, t_done = done.run.params.run.t_meas;
  if (!(t_new > t_done))
    throw io::InputError(params_file + ": key run.t_meas: " + core::number_text(t_new, 12) +
                         " must exceed the window " + out_file + " has done, t_meas = " +
                         core::number_text(t_done, 12) + " (--extend cannot shorten a run)");
  const auto final_file = final_state_path(out_file);
  if (!fs::exists(final_file))
    throw io::InputError(final_file + ": no such file: " + out_file +
                         " kept no final state to continue from (written by an older simulate, "
                         "or the file was removed): run it anew with the longer t_meas");
  done.final_state = io::read_bytes(final_file);
  return done;
}

}  // namespace simulate
