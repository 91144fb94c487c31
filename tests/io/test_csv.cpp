// write_csv / read_csv: exact text layout, bit-exact round trip, rejection of bad tables.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>

#include "files.h"
#include "io/csv.h"
#include "io/errors.h"

namespace fs = std::filesystem;
using test_support::ScratchDir;
using test_support::slurp;

TEST(Csv, ExactTextLayout) {
  const ScratchDir dir("csv");
  const auto path = dir / "t.csv";
  io::write_csv(path.string(), {"z [d_1]", "phi [1]"}, {{0.5, 1.5}, {0.25, 0.1}},
                {"family leidenfrost", "two\nlines"});
  EXPECT_EQ(slurp(path),
            "# family leidenfrost\n# two\n# lines\nz [d_1],phi [1]\n"
            "0.5,0.25\n1.5,0.10000000000000001\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST(Csv, RoundTripIsBitExact) {
  const ScratchDir dir("csv");
  const auto path = dir / "t.csv";
  const std::vector<double> a{0.1,
                              1.0 / 3.0,
                              -0.0,
                              1e-310,
                              std::numeric_limits<double>::max(),
                              M_PI,
                              -2.5e-17,
                              1e22,
                              123456789.123456789,
                              std::nextafter(1.0, 2.0)};
  std::vector<double> b;
  for (double x : a) b.push_back(std::exp(x * 1e-3) - 1.0);
  io::write_csv(path.string(), {"a [1]", "b [1]"}, {a, b}, {"provenance"});
  const auto t = io::read_csv(path.string());
  EXPECT_EQ(t.comment, (std::vector<std::string>{"provenance"}));
  EXPECT_EQ(t.header, (std::vector<std::string>{"a [1]", "b [1]"}));
  ASSERT_EQ(t.columns.size(), 2u);
  ASSERT_EQ(t.columns[0].size(), a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(std::memcmp(&t.columns[0][i], &a[i], sizeof(double)), 0) << i;
    EXPECT_EQ(std::memcmp(&t.columns[1][i], &b[i], sizeof(double)), 0) << i;
  }
}

TEST(Csv, BadTablesAreRejectedAndNothingIsWritten) {
  const ScratchDir dir("csv");
  const auto path = (dir / "t.csv").string();
  EXPECT_THROW(io::write_csv(path, {"a", "b"}, {{1, 2}, {3}}), io::RunError);
  EXPECT_THROW(io::write_csv(path, {"a", "b"}, {{1, 2}}), io::RunError);
  EXPECT_THROW(io::write_csv(path, {"a,b"}, {{1}}), io::RunError);
  EXPECT_THROW(io::write_csv(path, {}, {}), io::RunError);
  EXPECT_TRUE(fs::is_empty(dir));
  try {
    io::write_csv(path, {"z [d_1]", "phi [1]"}, {{1, 2, 3}, {3}});
    ADD_FAILURE();
  } catch (const io::RunError& e) {
    EXPECT_NE(std::string(e.what()).find("phi [1]"), std::string::npos) << e.what();
  }
  std::ofstream(dir / "broken.csv") << "a,b\n1,2\n3\n";
  EXPECT_THROW(io::read_csv((dir / "broken.csv").string()), io::InputError);
  std::ofstream(dir / "word.csv") << "a\nx1\n";
  EXPECT_THROW(io::read_csv((dir / "word.csv").string()), io::InputError);
  EXPECT_THROW(io::read_csv((dir / "absent.csv").string()), io::InputError);
}
