// The run-folder readers: the first byte picks the file the rest of the input is, a CSV log
// (report::CsvTable, ReportInputError), a joint plan or an SRB plan (JSON, std::invalid_argument
// naming the source when it is JSON but not a plan).

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "optimization/plan_io/joint_plan_io.h"
#include "optimization/plan_io/srb_plan_io.h"
#include "report/csv_table.h"
#include "report/report_input_error.h"
#include "test/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  switch (data[0] % 3) {
    case 0: {
      static const std::string path = (std::filesystem::temp_directory_path() /
                                       ("caper_fuzz_" + std::to_string(::getpid()) + ".csv"))
                                          .string();
      std::ofstream(path, std::ios::binary) << text;
      try {
        caper::report::CsvTable::Read(path);
      } catch (const caper::report::ReportInputError& e) {
        if (std::string(e.what()).rfind(path, 0) != 0) throw;
      }
      break;
    }
    default: {
      const nlohmann::json j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
      if (j.is_discarded()) break;  // not JSON: the file reader's own error (ReadJsonFile)
      try {
        if (data[0] % 3 == 1) {
          caper::opt::JointPlanFromJson(j, "fuzz.json");
        } else {
          caper::opt::SrbPlanFromJson(j, "fuzz.json");
        }
      } catch (const std::invalid_argument& e) {
        if (std::string(e.what()).find("fuzz.json") == std::string::npos) throw;
      }
    }
  }
  return 0;
}
