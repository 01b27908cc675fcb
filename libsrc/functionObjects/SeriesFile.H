// A function object's table of results in OpenFOAM's layout, <case>/postProcessing/<name>/<startTime>/<name>.dat
// (or <file>.dat there: the probes write one file a field):
// `#` lines that say what it is and name the columns, then one line per execution: time, step, the values, tab
// separated, each number in the shortest form that reads back as the same double.
//
// A restart continues its series rather than opening a new startTime folder beside it (OpenFOAM's way): the
// series is the folder of the latest start time at or before the restart's, and its lines from the restart's
// step on are dropped (the run being replaced wrote them, or a run killed after its last time directory), so a
// restarted run's file equals the uninterrupted run's. Where no folder starts at or before the restart time, a
// new one is named by it. Folders of later start times are left as they are.
//
// The constructor only reads: an existing series with other header lines is an error before anything is
// written. The first line written cuts the old series and appends. Each line goes to the file in one write(2),
// so a killed run leaves whole lines; a partial last line (a full disk) is dropped by the next run.
#pragma once
#include <cstdint>
#include <string>
#include <vector>
#include "functionObjects/FunctionObject.H"

namespace sph {

class SeriesFile {
public:
    // columns: the names of the values after time and step; file: the file's name without .dat (default: name).
    SeriesFile(const RunStart& start, const std::string& name, const std::string& description,
               const std::vector<std::string>& columns, const std::string& file = "");
    ~SeriesFile();
    SeriesFile(const SeriesFile&) = delete;
    SeriesFile& operator=(const SeriesFile&) = delete;

    void write(double time, std::int64_t step, const std::vector<double>& values);
    const std::string& path() const { return path_; }

private:
    void open();
    void append(const std::string& text);

    std::string path_;
    std::string header_;   // the # lines
    long keep_ = -1;       // bytes of the existing series to keep; -1: none, the header comes first
    int fd_ = -1;
};

} // namespace sph
