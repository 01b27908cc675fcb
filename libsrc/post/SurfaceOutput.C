#include "post/SurfaceOutput.H"
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include "caseio/CaseSettings.H"
#include "core/FatalError.H"
#include "core/Text.H"
#include "vtkio/VtkWriter.H"

namespace fs = std::filesystem;

namespace sph {

namespace {

constexpr const char* surfaceCsvName = "surface.csv";
constexpr const char* surfaceVtpName = "surface.vtp";
constexpr const char* elevationCsvName = "elevation.csv";

std::string surfaceHeader(int dimension) {
    return dimension == 2 ? "x,y,nx,ny,lambda" : "x,y,z,nx,ny,nz,lambda";
}

// The rows of a CSV file written by this module: the header must match, every row must hold
// `columns` numbers.
std::vector<std::vector<double>> readCsv(const std::string& path, const std::string& header) {
    std::ifstream in(path);
    if (!in) throw FatalError(where(path, 0) + "cannot open (run sphSurface first)");
    std::string line;
    if (!std::getline(in, line) || line != header)
        throw FatalError(where(path, 1) + "expected the header line '" + header + "', got '" + line + "'");
    const std::size_t columns = std::count(header.begin(), header.end(), ',') + 1;
    std::vector<std::vector<double>> rows;
    for (int lineNo = 2; std::getline(in, line); ++lineNo) {
        if (line.empty()) continue;
        std::vector<double> row;
        std::stringstream fields(line);
        std::string field;
        while (std::getline(fields, field, ',')) {
            char* end = nullptr;
            const double v = std::strtod(field.c_str(), &end);
            if (field.empty() || *end != '\0' || !std::isfinite(v))
                throw FatalError(where(path, lineNo) + "'" + field + "' is not a finite number");
            row.push_back(v);
        }
        if (row.size() != columns)
            throw FatalError(where(path, lineNo) + "expected " + std::to_string(columns) + " values, got " +
                             std::to_string(row.size()));
        rows.push_back(std::move(row));
    }
    return rows;
}

} // namespace

std::string surfaceOutputDir(const std::string& caseDir) { return caseDir + "/postProcessing/sphSurface"; }

std::vector<SurfacePoint> surfacePoints(const ParticleSnapshot& s, const FreeSurface& f) {
    std::vector<SurfacePoint> points;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (!f.surface[i]) continue;
        SurfacePoint q;
        for (int d = 0; d < 3; ++d) {
            q.x[d] = s.position[3 * i + d];
            q.normal[d] = f.normal[3 * i + d];
        }
        q.lambda = f.lambda[i];
        points.push_back(q);
    }
    std::sort(points.begin(), points.end(), [](const SurfacePoint& a, const SurfacePoint& b) {
        return std::lexicographical_compare(a.x, a.x + 3, b.x, b.x + 3);
    });
    return points;
}

std::vector<ElevationPoint> elevationProfile(const std::vector<SurfacePoint>& points, double xMin, double binWidth) {
    std::map<long, double> highest;
    for (const SurfacePoint& q : points) {
        const long bin = static_cast<long>(std::floor((q.x[0] - xMin) / binWidth));
        const auto it = highest.find(bin);
        if (it == highest.end()) highest.emplace(bin, q.x[1]);
        else it->second = std::max(it->second, q.x[1]);
    }
    std::vector<ElevationPoint> profile;
    for (const auto& [bin, height] : highest) profile.push_back({xMin + (bin + 0.5) * binWidth, height});
    return profile;
}

SurfaceTimeSummary writeSurfaceTime(const std::string& caseDir, const TimeDirectory& time,
                                    const PhysicsParameters& p, const FreeSurfaceSettings& settings) {
    const CaseState state = readTimeState(caseDir, time.name, p);
    ParticleSnapshot snap = makeSnapshot(state, p);
    const FreeSurface f = detectFreeSurface(snap, p, settings);
    const std::vector<SurfacePoint> points = surfacePoints(snap, f);
    const int dim = state.dimension;

    std::ostringstream csv;
    csv << surfaceHeader(dim) << "\n";
    for (const SurfacePoint& q : points) {
        for (int d = 0; d < dim; ++d) csv << number(q.x[d], 10) << ",";
        for (int d = 0; d < dim; ++d) csv << number(q.normal[d], 10) << ",";
        csv << number(q.lambda, 10) << "\n";
    }
    std::vector<ElevationPoint> profile;
    if (dim == 2) profile = elevationProfile(points, 0.0, settings.elevationBinWidth * p.dp);
    std::ostringstream elevation;
    elevation << "x,height\n";
    for (const ElevationPoint& e : profile) elevation << number(e.x, 10) << "," << number(e.height, 10) << "\n";

    snap.extraScalars.emplace_back("freeSurface", std::vector<double>(f.surface.begin(), f.surface.end()));
    snap.extraScalars.emplace_back("lambda", f.lambda);
    writeTimeDirectory(surfaceOutputDir(caseDir), time.name, [&](const std::string& dir) {
        writeTextFile(dir + "/" + surfaceCsvName, csv.str());
        if (dim == 2) writeTextFile(dir + "/" + elevationCsvName, elevation.str());
        writeVtp(dir + "/" + surfaceVtpName, snap);
    });
    return {state.fluidCount(), f.surfaceCount, profile.size()};
}

std::string writeSurfaceSeries(const std::string& caseDir) {
    const std::string dir = surfaceOutputDir(caseDir);
    std::vector<PvdEntry> series;
    for (const TimeDirectory& t : listTimes(caseDir))
        if (fs::exists(dir + "/" + t.name + "/" + surfaceVtpName)) series.push_back({t.value, t.name + "/" + surfaceVtpName});
    const std::string path = dir + "/sphSurface.pvd";
    writePvd(path, series);
    return path;
}

std::vector<SurfacePoint> readSurfaceCsv(const std::string& path, int dimension) {
    std::vector<SurfacePoint> points;
    for (const std::vector<double>& row : readCsv(path, surfaceHeader(dimension))) {
        SurfacePoint q;
        for (int d = 0; d < dimension; ++d) {
            q.x[d] = row[d];
            q.normal[d] = row[dimension + d];
        }
        q.lambda = row[2 * dimension];
        points.push_back(q);
    }
    return points;
}

std::vector<ElevationPoint> readElevationCsv(const std::string& path) {
    std::vector<ElevationPoint> profile;
    for (const std::vector<double>& row : readCsv(path, "x,height")) profile.push_back({row[0], row[1]});
    return profile;
}

} // namespace sph
