#include "FunctionObjectSupport.H"
#include <cstdlib>
#include <sstream>

namespace sphtest {

void addFunctions(const std::string& caseDir, const std::vector<std::pair<std::string, std::string>>& entries) {
    std::string text = "functions\n{\n";
    for (const auto& [name, body] : entries) text += "    " + name + "\n    {\n" + body + "    }\n";
    writeFile(caseDir + "/system/controlDict", readFile(caseDir + "/system/controlDict") + text + "}\n");
}

int lineOf(const std::string& file, const std::string& text) {
    std::istringstream in(readFile(file));
    std::string line;
    for (int n = 1; std::getline(in, line); ++n)
        if (line.find(text) != std::string::npos) return n;
    return 0;
}

void makeTank(const std::string& caseDir, const std::string& precision) {
    writeTankCase(caseDir, 0.02, 0.4, 0.2, 0.1, 0.05, precision);
    ASSERT_EQ(runApp("sphMakeCase", "-case " + caseDir).exitCode, 0);
}

RunResult solve(const std::string& caseDir, const std::string& options) {
    RunResult r = runApp("sphSolve", "-case " + caseDir + " " + options);
    EXPECT_EQ(r.exitCode, 0) << r.output;
    return r;
}

long stepsTaken(const RunResult& r) {
    const std::size_t at = r.output.find("End of run: ");
    EXPECT_NE(at, std::string::npos) << r.output;
    return at == std::string::npos ? -1 : std::strtol(r.output.c_str() + at + 12, nullptr, 10);
}

Series readSeries(const std::string& path) {
    Series s;
    std::istringstream in(readFile(path));
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind("#", 0) == 0) {
            s.header.push_back(line);
            continue;
        }
        std::vector<double> row;
        const char* at = line.c_str();
        for (char* end = nullptr;; at = end) {   // strtod: also "nan"
            const double v = std::strtod(at, &end);
            if (end == at) break;
            row.push_back(v);
        }
        s.rows.push_back(row);
    }
    return s;
}

std::string seriesPath(const std::string& caseDir, const std::string& name, const std::string& startTime,
                       const std::string& file) {
    return caseDir + "/postProcessing/" + name + "/" + startTime + "/" + (file.empty() ? name : file) + ".dat";
}

} // namespace sphtest
