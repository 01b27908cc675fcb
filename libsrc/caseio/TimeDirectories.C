#include "caseio/TimeDirectories.H"
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include "caseio/StateFile.H"
#include "core/FatalError.H"
#include "vtkio/VtkWriter.H"

namespace fs = std::filesystem;

namespace sph {

std::string timeName(double t) {
    char buffer[64];
    for (int digits = 6; digits <= 17; ++digits) {
        std::snprintf(buffer, sizeof buffer, "%.*g", digits, t);
        if (std::strtod(buffer, nullptr) == t || digits >= 12) break;
    }
    return buffer;
}

bool parseTime(const std::string& name, double& value) {
    if (name.empty()) return false;
    char* end = nullptr;
    value = std::strtod(name.c_str(), &end);
    return end && *end == '\0' && (std::isdigit(static_cast<unsigned char>(name[0])) || name[0] == '-');
}

std::string checkCaseDir(const std::string& caseDir) {
    std::string dir = caseDir.empty() ? "." : caseDir;
    while (dir.size() > 1 && dir.back() == '/') dir.pop_back();
    if (!fs::is_directory(dir)) throw FatalError("case folder '" + dir + "' does not exist");
    if (!fs::is_directory(dir + "/system"))
        throw FatalError("'" + dir + "' is not a case folder: it has no system/ directory");
    return dir;
}

std::vector<TimeDirectory> listTimes(const std::string& caseDir) {
    std::vector<TimeDirectory> times;
    for (const auto& entry : fs::directory_iterator(caseDir)) {
        if (!entry.is_directory()) continue;
        const std::string name = entry.path().filename().string();
        double value;
        if (parseTime(name, value) && fs::exists(entry.path() / stateFileName)) times.push_back({value, name});
    }
    std::sort(times.begin(), times.end(), [](const TimeDirectory& a, const TimeDirectory& b) { return a.value < b.value; });
    return times;
}

std::vector<TimeDirectory> selectTimes(const std::string& caseDir, const std::string& timeOption, bool latestTime) {
    const std::vector<TimeDirectory> all = listTimes(caseDir);
    if (all.empty()) throw FatalError("case '" + caseDir + "' has no time directories (run sphMakeCase first)");
    if (latestTime) return {all.back()};
    if (timeOption.empty()) return all;
    std::vector<TimeDirectory> chosen;
    std::stringstream list(timeOption);
    std::string name;
    while (std::getline(list, name, ',')) {
        double value;
        if (!parseTime(name, value)) throw FatalError("-time '" + name + "': not a time value");
        auto match = std::find_if(all.begin(), all.end(), [&](const TimeDirectory& t) {
            return t.name == name || std::abs(t.value - value) <= 1e-12 * std::max(1.0, std::abs(value));
        });
        if (match == all.end()) {
            std::string names;
            for (const TimeDirectory& t : all) names += (names.empty() ? "" : " ") + t.name;
            throw FatalError("-time " + name + ": no time directory '" + caseDir + "/" + name +
                             "'; available times: " + names);
        }
        chosen.push_back(*match);
    }
    return chosen;
}

void writeTimeDirectory(const std::string& caseDir, const std::string& name,
                        const std::function<void(const std::string&)>& fill) {
    const fs::path target = fs::path(caseDir) / name;
    const fs::path temp = fs::path(caseDir) / ("." + name + ".writing");
    const fs::path old = fs::path(caseDir) / ("." + name + ".old");
    fs::remove_all(temp);
    fs::create_directories(temp);
    fill(temp.string());
    if (fs::exists(target)) {
        fs::remove_all(old);
        fs::rename(target, old);
    }
    fs::rename(temp, target);
    fs::remove_all(old);
}

std::string caseName(const std::string& caseDir) {
    const fs::path dir = fs::absolute(caseDir).lexically_normal();
    const std::string name = dir.filename().string();
    return name.empty() ? dir.parent_path().filename().string() : name;
}

std::string writeSeries(const std::string& caseDir) {
    std::vector<PvdEntry> series;
    for (const TimeDirectory& t : listTimes(caseDir))
        if (fs::exists(fs::path(caseDir) / t.name / vtkFileName)) series.push_back({t.value, t.name + "/" + vtkFileName});
    const std::string path = (fs::path(caseDir) / (caseName(caseDir) + ".pvd")).string();
    writePvd(path, series);
    return path;
}

} // namespace sph
