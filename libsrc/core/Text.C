#include "core/Text.H"
#include <cstdio>
#include <filesystem>
#include <fstream>
#include "core/FatalError.H"

namespace sph {

std::string number(double v, int significantDigits) {
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, "%.*g", significantDigits, v);
    return buffer;
}

std::string byteSize(double bytes) {
    const char* const units[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
    int unit = 0;
    while (bytes >= 1024 && unit < 6) {
        bytes /= 1024;
        ++unit;
    }
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, unit ? "%.1f %s" : "%.0f %s", bytes, units[unit]);
    return buffer;
}

std::string durationText(double s) {
    char buffer[40];
    if (s < 120) std::snprintf(buffer, sizeof buffer, "%.1f s", s);
    else if (s < 7200) std::snprintf(buffer, sizeof buffer, "%.1f min", s / 60);
    else std::snprintf(buffer, sizeof buffer, "%.2f h", s / 3600);
    return buffer;
}

void writeTextFile(const std::string& path, const std::string& text) {
    const std::string temporary = path + ".tmp";
    {
        std::ofstream out(temporary);
        out << text;
        out.close();
        if (!out) throw FatalError(where(path, 0) + "cannot write");
    }
    std::filesystem::rename(temporary, path);
}

} // namespace sph
