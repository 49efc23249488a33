#include "core/walk_csv.hpp"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace walker {
namespace {

namespace fs = std::filesystem;

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path =
      (fs::temp_directory_path() / ("walker_csv_" + std::to_string(::getpid()) + "_" + name)).string();
  std::ofstream(path) << text;
  return path;
}

std::string read_error(const std::string& path) {
  try {
    WalkCsv::read(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(WalkCsv, ReadsColumnsByHeaderName) {
  const std::string path = write_temp("ok.csv",
                                      "t_s,lleg_joint_2,rleg_joint_2\n"
                                      "0.000,0.5,-1\n"
                                      "0.010,0.25,-2\n"
                                      "0.014,0.0,-3e-1\n");
  const WalkCsv csv = WalkCsv::read(path);
  EXPECT_EQ(csv.rows(), 3u);
  EXPECT_EQ(csv.path(), path);
  EXPECT_EQ(csv.column_names(), (std::vector<std::string>{"lleg_joint_2", "rleg_joint_2"}));
  EXPECT_EQ(csv.t_s(), (std::vector<double>{0.0, 0.01, 0.014}));
  EXPECT_EQ(csv.dof(Dof::r_hip2), (std::vector<double>{-1.0, -2.0, -0.3}));  // by name, not position
  EXPECT_EQ(csv.dof(Dof::l_hip2)[1], 0.25);
  EXPECT_TRUE(csv.has_column("rleg_joint_2"));
  EXPECT_FALSE(csv.has_column("t_s"));
  // Interpolation uses t_s (the 4 ms step), and clamps at both ends.
  EXPECT_DOUBLE_EQ(csv.interpolate(csv.dof(Dof::l_hip2), 0.012), 0.125);
  EXPECT_DOUBLE_EQ(csv.interpolate(csv.dof(Dof::l_hip2), -1.0), 0.5);
  EXPECT_DOUBLE_EQ(csv.interpolate(csv.dof(Dof::l_hip2), 9.0), 0.0);
  try {
    csv.dof(Dof::r_knee);
    FAIL() << "no error for a missing column";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("rleg_joint_4"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  fs::remove(path);
}

TEST(WalkCsv, ErrorsNameThePathAndLine) {
  EXPECT_NE(read_error("/no/such/walk.csv").find("/no/such/walk.csv"), std::string::npos);

  struct Case {
    const char* name;
    const char* text;
    const char* expect;
  };
  const Case cases[] = {
      {"bad_number.csv", "t_s,a\n0,1\n0.01,x1\n", "line 3"},
      {"short_row.csv", "t_s,a,b\n0,1,2\n0.01,1\n", "line 3: 2 fields"},
      {"no_time.csv", "time,a\n0,1\n0.01,2\n", "first column must be 't_s'"},
      {"backwards.csv", "t_s,a\n0,1\n0.02,2\n0.01,3\n", "line 4: t_s 0.01 does not increase"},
      {"empty.csv", "", "empty file"},
  };
  for (const Case& c : cases) {
    const std::string path = write_temp(c.name, c.text);
    const std::string e = read_error(path);
    EXPECT_NE(e.find(path), std::string::npos) << c.name << ": " << e;
    EXPECT_NE(e.find(c.expect), std::string::npos) << c.name << ": " << e;
    fs::remove(path);
  }
}

TEST(WalkCsv, ReadsTheReferenceWalk) {
  const std::string path = default_walk_csv_path();
  if (!fs::exists(path)) GTEST_SKIP() << "no reference CSV at " << path;
  const WalkCsv csv = WalkCsv::read(path);
  EXPECT_EQ(csv.rows(), 2608u);
  EXPECT_EQ(csv.column_names().size(), 21u);
  for (int k = 0; k < kDofCount; ++k) EXPECT_EQ(csv.dof(static_cast<Dof>(k)).size(), csv.rows());
  // First row: the mirror-symmetric crouch (README): hip pitch -20 deg, knee +40 deg.
  EXPECT_NEAR(csv.dof(Dof::r_hip1)[0] * 180.0 / M_PI, -20.0, 0.1);
  EXPECT_NEAR(csv.dof(Dof::l_knee)[0] * 180.0 / M_PI, 40.0, 0.1);
  // The time column has the part-join quirks: not every step is 10 ms.
  int odd_steps = 0;
  for (std::size_t i = 1; i < csv.rows(); ++i) odd_steps += std::abs(csv.t_s()[i] - csv.t_s()[i - 1] - 0.01) > 1e-6;
  EXPECT_GT(odd_steps, 0);
  EXPECT_NEAR(csv.t_s().back(), 26.05, 0.01);
}

}  // namespace
}  // namespace walker
