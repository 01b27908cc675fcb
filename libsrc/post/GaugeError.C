#include "post/GaugeError.H"
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include "caseio/TimeDirectories.H"
#include "core/FatalError.H"
#include "core/Text.H"
#include "dictionary/Dictionary.H"
#include "post/SurfaceError.H"

namespace fs = std::filesystem;

namespace sph {

namespace {

// The gauges' x from the header's last line: "# Time\tstep\tgauge(x1)\tgauge(x2) ...".
std::vector<double> gaugePositions(const std::string& header, const std::string& path) {
    std::vector<double> x;
    for (std::size_t at = header.find("gauge("); at != std::string::npos; at = header.find("gauge(", at + 6))
        x.push_back(std::strtod(header.c_str() + at + 6, nullptr));
    if (x.empty()) throw FatalError(path + ": no gauge(x) columns in its header; is it a waveGauges record?");
    return x;
}

// Appends one start folder's file, replacing the record's lines from its first time on.
void appendRecord(const std::string& path, GaugeRecord& r) {
    std::ifstream in(path);
    if (!in) throw FatalError("cannot read " + path);
    std::string line, header;
    std::vector<std::vector<double>> rows;
    while (std::getline(in, line)) {
        if (line.rfind("#", 0) == 0) {
            header = line;
            continue;
        }
        std::vector<double> row;
        const char* at = line.c_str();
        for (char* end = nullptr;; at = end) {   // strtod reads "nan" too
            const double v = std::strtod(at, &end);
            if (end == at) break;
            row.push_back(v);
        }
        if (!row.empty()) rows.push_back(row);
    }
    const std::vector<double> x = gaugePositions(header, path);
    if (!r.x.empty() && r.x != x) throw FatalError(path + ": other gauges than the earlier start folders'");
    r.x = x;
    r.level.resize(x.size());
    if (rows.empty()) return;
    std::size_t keep = 0;
    while (keep < r.time.size() && r.time[keep] < rows.front()[0]) ++keep;
    r.time.resize(keep);
    for (std::vector<double>& l : r.level) l.resize(keep);
    for (const std::vector<double>& row : rows) {
        if (row.size() != 2 + x.size()) throw FatalError(path + ": a line of " + std::to_string(row.size()) +
                                                         " numbers; expected time, step and " + std::to_string(x.size()) + " levels");
        r.time.push_back(row[0]);
        for (std::size_t g = 0; g < x.size(); ++g) r.level[g].push_back(row[2 + g]);
    }
}

// The wave of amplitude a passing x at t0, as a function of time.
double elevationAt(const SolitaryWave& wave, double x, double t0, double t) {
    return wave.elevation(x - wave.speed() * (t - t0));
}

} // namespace

GaugeRecord readGaugeRecord(const std::string& caseDir, const std::string& name) {
    const fs::path folder = fs::path(caseDir) / "postProcessing" / name;
    std::vector<std::pair<double, std::string>> starts;
    if (fs::is_directory(folder))
        for (const auto& e : fs::directory_iterator(folder)) {
            double t = 0;
            if (e.is_directory() && parseTime(e.path().filename().string(), t) && fs::exists(e.path() / (name + ".dat")))
                starts.push_back({t, e.path().filename().string()});
        }
    if (starts.empty()) throw FatalError("no waveGauges record " + (folder / "<startTime>" / (name + ".dat")).string() +
                                         ": run sphSolve (or sphProbes) with that function object first");
    std::sort(starts.begin(), starts.end());
    GaugeRecord r;
    for (const auto& start : starts) appendRecord((folder / start.second / (name + ".dat")).string(), r);
    return r;
}

std::vector<GaugeError> compareGauges(const GaugeRecord& record, const GaugeErrorSettings& s) {
    std::vector<GaugeError> result;
    SolitaryWaveModel model = s.wave;
    model.crest = SolitaryWaveModel::Crest::fit;
    for (std::size_t g = 0; g < record.x.size(); ++g) {
        const double x = record.x[g];
        std::vector<double> t, eta;
        for (std::size_t i = 0; i < record.time.size(); ++i)
            if (record.time[i] >= s.startTime - 1e-12 && std::isfinite(record.level[g][i])) {
                t.push_back(record.time[i]);
                eta.push_back(record.level[g][i] - s.stillWaterLevel);
            }
        if (t.empty()) throw FatalError("gauge at x = " + number(x) + ": no level recorded from startTime " + number(s.startTime));
        // Start: the highest sample's time as t0 and its elevation as a.
        const std::size_t peak = std::max_element(eta.begin(), eta.end()) - eta.begin();
        double t0 = t[peak];
        SolitaryWave wave{model.depth, model.fitAmplitude ? std::max(eta[peak], 1e-6 * model.depth) : model.amplitude, x,
                          model.gravity, model.theory};
        for (int pass = 0; pass < 3; ++pass) {
            const double c = wave.speed();
            std::vector<ElevationSample> mapped(t.size());
            for (std::size_t i = 0; i < t.size(); ++i) mapped[i] = {x - c * (t[i] - t0), eta[i]};
            const SolitaryWave fitted = fitSolitaryWave(model, t0, mapped);
            t0 += (x - fitted.crest) / c;   // the mapped crest sits at x - c (t0' - t0)
            wave = fitted;
            wave.crest = x;
        }
        std::vector<double> analytic, detected;
        const double halfDuration = s.crestWindow > 0 ? s.crestWindow / (wave.inverseLength() * wave.speed()) : INFINITY;
        for (std::size_t i = 0; i < t.size(); ++i)
            if (std::abs(t[i] - t0) <= halfDuration) {
                analytic.push_back(elevationAt(wave, x, t0, t[i]));
                detected.push_back(eta[i]);
            }
        if (analytic.empty()) throw FatalError("gauge at x = " + number(x) + ": no sample within crestWindow of the crest's passage");
        result.push_back({x, relativeError(analytic, detected), analytic.size(), wave.amplitude, t0});
    }
    return result;
}

bool readGaugeErrorSettings(const Dictionary& dict, const PhysicsParameters& p, GaugeErrorSettings& s) {
    if (!dict.found("gauges")) return false;
    const Dictionary& c = dict.subDict("gauges");
    c.checkKeys({"functionObject", "theory", "depth", "amplitude", "startTime", "crestWindow"});
    s.functionObject = c.word("functionObject");
    readSolitaryWaveModel(dict, "gauges", c, p, s.wave, s.stillWaterLevel);
    s.startTime = c.scalar("startTime", 0);
    s.crestWindow = c.found("crestWindow") ? c.positiveScalar("crestWindow") : 0.0;
    return true;
}

void compareGaugesOfCase(const std::string& caseDir, const GaugeErrorSettings& s, std::ostream& log) {
    const std::vector<GaugeError> errors = compareGauges(readGaugeRecord(caseDir, s.functionObject), s);
    std::ostringstream csv;
    csv << "x,error_percent,samples,amplitude,amplitude_source,arrival_time\n";
    const char* source = s.wave.fitAmplitude ? "fitted" : "given";
    log << "\nGauges of " << s.functionObject << " against the " << theoryName(s.wave.theory)
        << " solitary wave passing each, fitted in time" << (s.crestWindow > 0 ? ", |t - t0| <= " + number(s.crestWindow) + "/(k c)" : "")
        << ":\n";
    for (const GaugeError& e : errors) {
        csv << number(e.x) << "," << number(e.error) << "," << e.samples << "," << number(e.amplitude) << "," << source << ","
            << number(e.arrival) << "\n";
        log << "  x = " << number(e.x) << " m  error " << number(e.error) << " %  (" << e.samples << " samples, a = "
            << number(e.amplitude) << " m " << source << ", crest passes at t0 = " << number(e.arrival) << " s)\n";
    }
    const std::string out = caseDir + "/postProcessing/sphError";
    fs::create_directories(out);
    writeTextFile(out + "/gauges.csv", csv.str());
    log << "Wrote " << out << "/gauges.csv\n";
}

} // namespace sph
