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
