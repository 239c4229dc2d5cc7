// Fuzz regression: every file in tests/data/regress/HARNESS/ goes through the very function
// the libFuzzer harness HARNESS runs (fuzz/harness.hpp). Passing: no crash, no sanitizer report, and
// nothing but IoError/InvalidInput (swallowed by the harness) thrown. Cost: one read per file.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "harness.hpp"

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::vector<fs::path> inputs_of(const std::string& harness) {
    std::vector<fs::path> files;
    const fs::path dir = fs::path(MESHBREP_TEST_DATA) / "regress" / harness;
    if (!fs::is_directory(dir)) return files;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.is_regular_file() && e.path().extension() != ".md") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    return files;
}

}  // namespace

TEST_CASE("fuzz regression inputs run through their harness without a finding") {
    for (const auto& h : meshbrep::fuzz::kHarnesses) {
        const auto files = inputs_of(h.name);
        INFO("harness " << h.name);
        CHECK(!files.empty());  // every harness keeps at least a few nasty inputs
        for (const auto& f : files) {
            INFO("input " << f.string());
            const std::string data = slurp(f);
            try {
                h.run(data);
                SUCCEED();
            } catch (const std::exception& e) {
                FAIL("finding: " << typeid(e).name() << ": " << e.what());
            } catch (...) {
                FAIL("finding: an exception not derived from std::exception");
            }
        }
    }
}
