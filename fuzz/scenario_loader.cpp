// libFuzzer target: the scenario loader (ow::scenarios::loadScenarioString: YAML syntax, schema,
// validation) on arbitrary text; a first line "--set KEY=VALUE" is applied as an override.
// Asserted: it returns a scenario or throws ow::scenarios::ScenarioError whose message starts
// with "SOURCE:LINE:COLUMN: " (any other exception, a crash or a sanitizer report is a finding).
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "fuzz_support.hpp"
#include "ow/scenarios/scenario_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> overrides;
  if (text.rfind("--set ", 0) == 0) {
    const std::size_t eol = text.find('\n');
    overrides.push_back(text.substr(6, eol == std::string::npos ? std::string::npos : eol - 6));
    text = eol == std::string::npos ? std::string() : text.substr(eol + 1);
  }
  try {
    const ow::scenarios::ScenarioSpec spec =
        ow::scenarios::loadScenarioString(text, "fuzz.yaml", overrides);
    (void)spec;
  } catch (const ow::scenarios::ScenarioError& e) {
    // "fuzz.yaml:LINE:COLUMN: ..." or "<--set ARG>:LINE:COLUMN: ..."
    const char* what = e.what();
    ow::fuzz::check(
        std::strncmp(what, "fuzz.yaml:", 10) == 0 || std::strncmp(what, "<--set ", 7) == 0, 0,
        "a ScenarioError without its source:", what);
  }
  return 0;
}
