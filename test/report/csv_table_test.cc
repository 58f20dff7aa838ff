#include "report/csv_table.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "report/report_input_error.h"
#include "test/report/synthetic_run.h"

namespace caper::report {
namespace {

std::string WriteText(const std::string& name, const std::string& text) {
  const std::string path = (std::filesystem::path(testing::FreshTestDir()) / name).string();
  std::ofstream(path) << text;
  return path;
}

std::string ErrorOf(const std::string& path) {
  try {
    CsvTable::Read(path);
  } catch (const ReportInputError& e) {
    return e.what();
  }
  return "";
}

TEST(CsvTableTest, ReadsColumnsByName) {
  const std::string path = WriteText("t.csv", "time, a,b\r\n0,1,2\n0.001,nan,-3e2\n");
  const CsvTable table = CsvTable::Read(path);
  EXPECT_EQ(table.rows(), 2);
  EXPECT_EQ(table.Column("a")[0], 1.0);
  EXPECT_TRUE(std::isnan(table.Column("a")[1]));
  EXPECT_EQ(table.Column("b")[1], -300.0);
  EXPECT_TRUE(table.Has("time"));
}

TEST(CsvTableTest, ErrorsNameFileLineAndColumn) {
  const std::string bad_cell = WriteText("cell.csv", "time,z\n0,1\n0.001,abc\n");
  EXPECT_EQ(ErrorOf(bad_cell), bad_cell + ":3: column 'z': 'abc' is not a number");
  const std::string short_row = WriteText("row.csv", "time,z\n0\n");
  EXPECT_EQ(ErrorOf(short_row), short_row + ":2: 1 cells, the header has 2");
  const std::string twice = WriteText("twice.csv", "time,z,z\n");
  EXPECT_NE(ErrorOf(twice).find("column 'z' appears twice"), std::string::npos);
  EXPECT_NE(ErrorOf(WriteText("empty.csv", "")).find("no header row"), std::string::npos);
  EXPECT_NE(ErrorOf("/nonexistent/x.csv").find("cannot be read"), std::string::npos);

  const CsvTable table = CsvTable::Read(WriteText("ok.csv", "time,z\n0,1\n"));
  try {
    table.Require({"time", "qx"});
    FAIL() << "no throw";
  } catch (const ReportInputError& e) {
    EXPECT_NE(std::string(e.what()).find("no column 'qx'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("ok.csv"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace caper::report
