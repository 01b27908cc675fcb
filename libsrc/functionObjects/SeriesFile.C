#include "functionObjects/SeriesFile.H"
#include <fcntl.h>
#include <unistd.h>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include "caseio/TimeDirectories.H"
#include "core/FatalError.H"

namespace fs = std::filesystem;

namespace sph {

namespace {

// postProcessing/<name>/<startTime>/<name>.dat: the series holding the restart time (the latest start at or
// before it, with the tolerance of a time name), else a new one started at it.
std::string seriesPath(const RunStart& start, const std::string& name, const std::string& file) {
    const fs::path root = fs::path(start.caseDir) / "postProcessing" / name;
    const double latest = start.time + 1e-12 * std::max(1.0, std::abs(start.time));
    std::string folder = timeName(start.time);
    double best = -std::numeric_limits<double>::infinity();
    if (fs::is_directory(root))
        for (const auto& entry : fs::directory_iterator(root)) {
            const std::string candidate = entry.path().filename().string();
            double t;
            if (entry.is_directory() && parseTime(candidate, t) && t <= latest && t > best) {
                best = t;
                folder = candidate;
            }
        }
    return (root / folder / ((file.empty() ? name : file) + ".dat")).string();
}

// The shortest text that reads back as v (std::to_chars), so the file holds the exact values.
std::string number(double v) {
    char buffer[32];
    const std::to_chars_result r = std::to_chars(buffer, buffer + sizeof buffer, v);
    return std::string(buffer, r.ptr);
}

} // namespace

SeriesFile::SeriesFile(const RunStart& start, const std::string& name, const std::string& description,
                       const std::vector<std::string>& columns, const std::string& file)
    : path_(seriesPath(start, name, file)) {
    header_ = "# " + description + "\n# Time\tstep";
    for (const std::string& column : columns) header_ += "\t" + column;
    header_ += "\n";
    std::ifstream in(path_, std::ios::binary);
    if (!in) return;
    // The old series' header, then its lines up to the first of the restart's step or later.
    std::string line, header;
    long offset = 0;
    int lineNumber = 0;
    while (std::getline(in, line) && !in.eof()) {   // eof: a last line without its newline, dropped
        ++lineNumber;
        if (line.rfind("#", 0) == 0 && offset == static_cast<long>(header.size())) {
            header += line + "\n";
        } else {
            char *timeEnd = nullptr, *stepEnd = nullptr;
            std::strtod(line.c_str(), &timeEnd);
            const long long step = std::strtoll(timeEnd, &stepEnd, 10);
            if (timeEnd == line.c_str() || stepEnd == timeEnd || (*stepEnd != '\t' && *stepEnd != '\0'))
                throw FatalError(where(path_, lineNumber) + "not a line of this series (time, step, values)");
            if (step >= start.step) break;
        }
        offset += static_cast<long>(line.size()) + 1;
    }
    if (offset > 0 && header != header_)
        throw FatalError(where(path_, 1) + "this series' header is not the one function object '" + name +
                         "' writes (another type of that name?); remove the file or rename the function object");
    keep_ = offset > 0 ? offset : -1;
}

SeriesFile::~SeriesFile() {
    if (fd_ >= 0) ::close(fd_);
}

void SeriesFile::open() {
    fs::create_directories(fs::path(path_).parent_path());
    if (keep_ >= 0 && ::truncate(path_.c_str(), keep_) != 0)
        throw FatalError(where(path_, 0) + "cannot cut the series at the restart: " + std::strerror(errno));
    if (keep_ < 0) fs::remove(path_);   // nothing of it is kept (no header yet, or a partial line)
    fd_ = ::open(path_.c_str(), O_WRONLY | O_APPEND | O_CREAT, 0644);
    if (fd_ < 0) throw FatalError(where(path_, 0) + "cannot open: " + std::strerror(errno));
    if (keep_ < 0) append(header_);
}

void SeriesFile::append(const std::string& text) {
    if (::write(fd_, text.data(), text.size()) != static_cast<ssize_t>(text.size()))
        throw FatalError(where(path_, 0) + "cannot write: " + std::strerror(errno));
}

void SeriesFile::write(double time, std::int64_t step, const std::vector<double>& values) {
    if (fd_ < 0) open();
    std::string line = number(time) + "\t" + std::to_string(step);
    for (double v : values) line += "\t" + number(v);
    append(line + "\n");
}

} // namespace sph
