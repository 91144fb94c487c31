// The kind of a pipeline file told from its content, and the readers' messages when handed a
// file of another kind (every stage with every kind: tests/reliability/test_bad_input.cpp).
#include <gtest/gtest.h>

#include <filesystem>

#include "build.h"
#include "files.h"
#include "io/errors.h"
#include "io/fields_h5.h"
#include "io/file_kind.h"
#include "io/h5_file.h"
#include "io/json_reader.h"
#include "io/lfo_h5.h"
#include "io/manifest.h"
#include "io/params.h"
#include "io/run_h5.h"
#include "synthetic_record.h"

namespace fs = std::filesystem;

namespace {

using io::FileKind;
const std::string kRoot = test_support::kSourceDir;

std::string error_of(const std::function<void()>& read) {
  try {
    read();
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "";
}

// Every JSON input of the repository is of the kind its folder says, and its reader (the strict
// one, with the file's Keys) accepts it.
TEST(FileKind, EveryParamsFileIsToldAndReadByItsReader) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(kRoot + "/params/study")) {
    EXPECT_EQ(io::identify_file(e.path()), FileKind::study_json) << e.path();
    EXPECT_NO_THROW(io::read_study(e.path())) << e.path();
    ++n;
  }
  for (const auto& e : fs::directory_iterator(kRoot + "/params/reference")) {
    EXPECT_EQ(io::identify_file(e.path()), FileKind::reference_json) << e.path();
    EXPECT_NO_THROW(io::read_reference(e.path())) << e.path();
    ++n;
  }
  // The bench's inputs: RUN.json files of the box scene and a study.
  for (const char* f :
       {"params/bench/box_phi030.json", "params/bench/box_phi045.json",
        "tests/simulate/mda_leidenfrost.json", "tests/simulate/mda_box.json",
        "tests/simulate/determinism.json", "tests/coarsegrain/leidenfrost_short.json"}) {
    EXPECT_EQ(io::identify_file(kRoot + "/" + f), FileKind::run_json) << f;
    EXPECT_NO_THROW(io::read_run_file(kRoot + "/" + f)) << f;
    ++n;
  }
  EXPECT_EQ(io::identify_file(kRoot + "/params/bench/leidenfrost_d1_8.json"), FileKind::study_json);
  EXPECT_NO_THROW(io::read_study(kRoot + "/params/bench/leidenfrost_d1_8.json"));
  EXPECT_GE(n, 12);
}

TEST(FileKind, HDF5FilesByTheirMarksAndNothingForOthers) {
  const test_support::ScratchDir dir("file_kind");
  const auto run = (dir / "RUN.h5").string();
  io::write_run_h5(run, h5test::synthetic_record("leidenfrost", 5, 4, 13, 3, 7));
  EXPECT_EQ(io::identify_file(run), FileKind::run_h5);
  // A file named like a run is told by its content: an HDF5 file of other content, a damaged
  // RUN.h5, text, an empty file, a folder and no file are of no kind.
  {
    io::H5Writer w((dir / "other.h5").string());
    w.write("x", std::vector<double>{1, 2});
    w.attr("/", "creator", "someone else");
    w.commit();
  }
  fs::copy_file(run, dir / "half.h5");
  fs::resize_file(dir / "half.h5", fs::file_size(dir / "half.h5") / 2);
  test_support::write_file(dir / "text.h5", "not HDF5\n");
  test_support::write_file(dir / "empty.h5", "");
  for (const char* f : {"other.h5", "half.h5", "text.h5", "empty.h5", ".", "nowhere.h5"})
    EXPECT_EQ(io::identify_file((dir / f).string()), FileKind::unknown) << f;
}

TEST(FileKind, AReaderGivenAnotherKindSaysWhatItWasGiven) {
  const test_support::ScratchDir dir("file_kind_readers");
  const auto run = (dir / "RUN.h5").string();
  io::write_run_h5(run, h5test::synthetic_record("leidenfrost", 5, 4, 13, 3, 7));
  const std::string study = kRoot + "/params/study/ci.json",
                    ref = kRoot + "/params/reference/dissipative.json",
                    run_json = kRoot + "/tests/simulate/mda_leidenfrost.json";
  const std::string program = program_invocation_short_name;
  const auto says = [&](const std::function<void()>& read, const std::string& file,
                        const std::string& is, const std::string& reads) {
    EXPECT_EQ(error_of(read), file + " is " + is + "; " + program + " reads " + reads + " here");
  };
  says([&] { io::read_fields_h5(run); }, run, "a RUN.h5 (written by simulate)",
       "a FIELDS.h5 (written by coarsegrain)");
  says([&] { io::read_lfo_h5(run); }, run, "a RUN.h5 (written by simulate)",
       "an LFO.h5 (written by lfo)");
  says([&] { io::read_run_h5(study); }, study, "a study file (params/study/<name>.json)",
       "a RUN.h5 (written by simulate)");
  says([&] { io::read_run_file(run); }, run, "a RUN.h5 (written by simulate)",
       "a RUN.json (written by scale, or by hand)");
  says([&] { io::read_study(run_json); }, run_json, "a RUN.json (written by scale, or by hand)",
       "a study file (params/study/<name>.json)");
  says([&] { io::read_reference(study); }, study, "a study file (params/study/<name>.json)",
       "a reference system file (params/reference/<family>.json)");
  says([&] { io::read_manifest(ref); }, ref,
       "a reference system file (params/reference/<family>.json)",
       "a manifest.json (written by scale)");
  // JSON parsed without a kind in mind still says what an HDF5 file is.
  EXPECT_EQ(error_of([&] { io::parse_json_file(run); }),
            run + " is a RUN.h5 (written by simulate), not a JSON file");
}

// A file of the reader's own kind, or of none, keeps the reader's own message.
TEST(FileKind, OwnKindOrNoKindKeepsTheReadersMessage) {
  const test_support::ScratchDir dir("file_kind_own");
  const auto half = (dir / "RUN.h5").string();
  io::write_run_h5(half, h5test::synthetic_record("leidenfrost", 5, 4, 13, 3, 7));
  fs::resize_file(half, fs::file_size(half) / 2);
  EXPECT_NE(error_of([&] { io::read_run_h5(half); }).find("truncated or corrupt"),
            std::string::npos);
  const auto bad_json = dir / "RUN.json";
  test_support::write_file(bad_json, R"({"scene": "leidenfrost", "system": 1})");
  EXPECT_EQ(error_of([&] { io::read_run_file(bad_json.string()); }),
            bad_json.string() + ": key system: must be a JSON object, got 1");
  EXPECT_NE(error_of([&] { io::read_run_h5((dir / "nowhere.h5").string()); }).find("no such file"),
            std::string::npos);
}

}  // namespace
