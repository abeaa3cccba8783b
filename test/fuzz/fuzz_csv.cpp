// CSV files (designs, responses, tables): parseCsv and numbers() refuse bad text with
// io::CsvError; every number they give is finite.
#include "agri_machine_stack/io/csv_table.hpp"
#include "fuzz_target.hpp"

using namespace agri_machine_stack::io;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  CsvTable t;
  try {
    t = parseCsv(std::string(reinterpret_cast<const char*>(data), size), "fuzz.csv");
  } catch (const CsvError&) {
    return 0;
  }
  if (t.rows.size() != t.lines.size()) agri_fuzz::broken("rows and their line numbers differ");
  for (const auto& r : t.rows) {
    if (r.size() != t.header.size()) agri_fuzz::broken("a row of another width than the header");
  }
  for (const std::string& name : t.header) {
    try {
      for (double v : t.numbers(name)) agri_fuzz::finite(v, "a CSV number");
    } catch (const CsvError&) {
    }
  }
  return 0;
}
