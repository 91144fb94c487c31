// The strict JSON reader: every unknown key of a file named at once with the closest known key,
// the Keys a reader gives kept in step with what it reads, and the key-by-key diff of two files.
#include <gtest/gtest.h>

#include <stdexcept>

#include "io/errors.h"
#include "io/json_diff.h"
#include "io/json_reader.h"

namespace {

using io::Keys;
using Json = nlohmann::json;

const Keys& sample_keys() {
  static const Keys k = {{"name", {}},
                         {"run", {{"t_eq", {}}, {"t_meas", {}}, {"seed", {}}}},
                         {"families", Keys::each({{"diameters", {}}, {"t_eq", {}}})},
                         {"rows", {{"d", {}}, {"tag", {}}}},
                         {"notes", {}}};
  return k;
}

std::string error_of(const Json& j) {
  try {
    io::JsonObject o(j, "f.json", sample_keys());
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ClosestKey, TyposOfOneOrTwoEditsAndNothingForFarKeys) {
  const std::vector<std::string> run = {"T0",      "t_eq", "t_meas", "dt_ts",   "dt_prof",
                                        "dt_snap", "dz",   "z_top",  "dt_tick", "dt_block"};
  EXPECT_EQ(io::closest_key("t_mesa", run), "t_meas");  // two letters swapped: one edit
  EXPECT_EQ(io::closest_key("t_meaz", run), "t_meas");
  EXPECT_EQ(io::closest_key("dt_tik", run), "dt_tick");
  EXPECT_EQ(io::closest_key("t0", run), "T0");  // case is ignored
  EXPECT_EQ(io::closest_key("dt_blok", run), "dt_block");
  EXPECT_EQ(io::closest_key("lfo_segmnet", {"lfo_segment", "seeds", "start"}), "lfo_segment");
  EXPECT_EQ(io::closest_key("omgea", {"A", "omega", "phase", "model"}), "omega");
  EXPECT_EQ(io::closest_key("colour", {"d", "N", "r", "r_wall", "t_c", "g", "l"}), "");
  EXPECT_EQ(io::closest_key("temperature", run), "");
  EXPECT_EQ(io::closest_key("x", {"d"}), "");  // one letter replaced is not a typo of it
  EXPECT_EQ(io::closest_key("t_meas", {}), "");
}

TEST(JsonReader, EveryUnknownKeyOfTheFileInOneMessage) {
  auto j = Json::parse(R"({"name": "x", "nmae": 1,
      "run": {"t_eq": 1, "t_mesa": 2, "seed": 3},
      "families": {"granite": {"diameters": [1], "diametres": [2]}, "basalt": {"t_eqq": 1}},
      "rows": [{"d": 1, "tag": "a"}, {"d": 2, "tga": "b"}],
      "notes": {"anything": {"goes": 1}}})");
  const auto m = error_of(j);
  EXPECT_EQ(m,
            "f.json: "
            "key families.basalt.t_eqq: unknown key (did you mean \"t_eq\", which is absent?); "
            "key families.granite.diametres: unknown key (did you mean \"diameters\"?); "
            "key nmae: unknown key (did you mean \"name\"?); "
            "key rows[1].tga: unknown key (did you mean \"tag\", which is absent?); "
            "key run.t_mesa: unknown key (did you mean \"t_meas\", which is absent?)");
  // Nothing unknown: no error, and the free-form notes are not checked.
  j.erase("nmae");
  j["run"].erase("t_mesa");
  j["families"]["granite"].erase("diametres");
  j["families"]["basalt"].erase("t_eqq");
  j["rows"][1].erase("tga");
  EXPECT_EQ(error_of(j), "");
  EXPECT_EQ(io::unknown_keys(j, sample_keys()), std::vector<std::string>{});
}

// The check comes first: a typo is named, not the required key it leaves missing.
TEST(JsonReader, UnknownKeysComeBeforeMissingOnes) {
  const auto j = Json::parse(R"({"name": "x", "run": {"t_eq": 1, "t_mesa": 2, "seed": 3}})");
  try {
    const io::JsonObject o(j, "f.json", sample_keys());
    o.object("run").number("t_meas", io::Range::positive());
    ADD_FAILURE() << "accepted";
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("key run.t_mesa: unknown key"), std::string::npos)
        << e.what();
    EXPECT_EQ(std::string(e.what()).find("missing"), std::string::npos) << e.what();
  }
}

// A reader that asks for a key its Keys do not list is a programming error, caught by any read.
TEST(JsonReader, AReaderAskingForAnUnlistedKeyIsALogicError) {
  const auto j = Json::parse(R"({"name": "x", "run": {"t_eq": 1}})");
  const io::JsonObject o(j, "f.json", sample_keys());
  EXPECT_THROW(o.has("nmae"), std::logic_error);
  EXPECT_THROW(o.object("run").number("t_eqq", io::Range::positive()), std::logic_error);
  EXPECT_EQ(o.string("name"), "x");
  // Without Keys nothing is listed, and finish() names the keys no accessor read, all at once.
  const auto k = Json::parse(R"({"name": "x", "nmae": 1, "colour": 2})");
  const io::JsonObject free(k, "g.json");
  EXPECT_EQ(free.string("name"), "x");
  try {
    free.finish();
    ADD_FAILURE() << "finish accepted unread keys";
  } catch (const io::InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "g.json: key colour: unknown key; key nmae: unknown key (did "
              "you mean \"name\"?)");
  }
}

TEST(JsonReader, ArraysOfObjects) {
  const auto j = Json::parse(R"({"rows": [{"d": 1, "tag": "a"}, 3]})");
  const io::JsonObject o(j, "f.json", sample_keys());
  try {
    o.objects("rows");
    ADD_FAILURE() << "accepted a number among the rows";
  } catch (const io::InputError& e) {
    EXPECT_EQ(std::string(e.what()), "f.json: key rows[1]: must be a JSON object, got 3");
  }
  const auto good = Json::parse(R"({"rows": [{"d": 1, "tag": "a"}]})");
  const io::JsonObject g(good, "f.json", sample_keys());
  const auto rows = g.objects("rows");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].where("d"), "f.json: key rows[0].d");
  EXPECT_EQ(rows[0].number("d", io::Range::positive()), 1);
}

TEST(JsonDiff, KeyPathsWithBothValues) {
  const auto a = Json::parse(R"({"system": {"r": 0.85, "N": 150, "floor": {"A": 0.1}},
                                "run": {"seed": 1}, "extra": true})");
  const auto b = Json::parse(R"({"system": {"r": 0.9, "N": 150, "floor": {"A": 0.2, "x": [1]}},
                                "run": {"seed": 1}})");
  const auto d = io::json_diff(a, b);
  ASSERT_EQ(d.size(), 4u);
  EXPECT_EQ(io::diff_lines(d, "the file", "scale's"),
            "  extra: true in the file, absent in scale's\n"
            "  system.floor.A: 0.1 in the file, 0.2 in scale's\n"
            "  system.floor.x: absent in the file, [1] in scale's\n"
            "  system.r: 0.85 in the file, 0.9 in scale's\n");
  EXPECT_TRUE(io::json_diff(a, a).empty());
  const auto whole = io::json_diff(Json(1), Json::array());
  ASSERT_EQ(whole.size(), 1u);
  EXPECT_EQ(whole[0].key, "");
}

}  // namespace
