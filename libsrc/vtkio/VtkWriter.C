#include "vtkio/VtkWriter.H"

#include "core/FatalError.H"
#include "vtkio/InlineBinary.H"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <cstdint>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <numeric>
#include <thread>
#include <set>

namespace sph {

namespace {

template <class T>
using Ptr = vtkSmartPointer<T>;

const char* const standardArrays[] = {"velocity", "density", "pressure", "kind", "id"};

// VTK reports failures through ErrorEvent and, by default, prints them to stderr. Observing the event
// on the writer/reader and on its executive (which adds its own "returned failure" report) keeps the
// first, most specific message for the FatalError and stops VTK's printout, so the user sees one
// error with the fixed prefix instead of VTK noise followed by ours.
class ErrorCatcher {
public:
    explicit ErrorCatcher(vtkAlgorithm* watched) {
        command_->SetClientData(&message_);
        command_->SetCallback([](vtkObject*, unsigned long, void* clientData, void* callData) {
            auto& message = *static_cast<std::string*>(clientData);
            if (message.empty() && callData) message = static_cast<const char*>(callData);
        });
        watched->AddObserver(vtkCommand::ErrorEvent, command_);
        watched->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, command_);
    }
    bool failed() const { return !message_.empty(); }
    // VTK's messages start with file/line/object details and end with a newline; keep it on one line.
    std::string detail() const {
        std::string text = message_;
        while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
        for (char& c : text)
            if (c == '\n') c = ' ';
        return text.empty() ? std::string() : " (VTK: " + text + ")";
    }

private:
    std::string message_;
    Ptr<vtkCallbackCommand> command_ = Ptr<vtkCallbackCommand>::New();
};

void checkSize(const std::string& path, const char* what, std::size_t actual, std::size_t expected) {
    if (actual != expected)
        throw FatalError(where(path, 0) + "cannot write snapshot: " + what + " has " + std::to_string(actual) +
                         " values, expected " + std::to_string(expected));
}

// Renames the finished temporary onto its final name; the temporary is removed if that fails so no
// stray ".tmp" is left next to the output.
void commit(const std::string& tmp, const std::string& path) {
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        const std::string reason = std::strerror(errno);
        std::remove(tmp.c_str());
        throw FatalError(where(path, 0) + "cannot rename " + tmp + " onto it: " + reason);
    }
}

std::string xmlEscaped(const std::string& text) {
    std::string out;
    for (char c : text) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&apos;"; break;
            default: out += c;
        }
    }
    return out;
}

vtkDataArray* requiredArray(const std::string& path, vtkPointData* pd, const char* name, int components) {
    vtkDataArray* array = pd->GetArray(name);
    if (!array)
        throw FatalError(where(path, 0) + "point array \"" + name + "\" is missing");
    if (array->GetNumberOfComponents() != components)
        throw FatalError(where(path, 0) + "point array \"" + name + "\" has " +
                         std::to_string(array->GetNumberOfComponents()) + " components, expected " +
                         std::to_string(components));
    return array;
}

} // namespace

void writeVtp(const std::string& path, const ParticleSnapshot& s, int threads) {
    const std::size_t n = s.size();
    checkSize(path, "position", s.position.size(), 3 * n);
    checkSize(path, "velocity", s.velocity.size(), 3 * n);
    checkSize(path, "density", s.density.size(), n);
    checkSize(path, "pressure", s.pressure.size(), n);
    checkSize(path, "id", s.id.size(), n);
    // Two arrays of one name would leave a reader one of them.
    std::set<std::string> names(std::begin(standardArrays), std::end(standardArrays));
    for (const auto& [name, values] : s.extraScalars) {
        if (name.empty() || !names.insert(name).second)
            throw FatalError(where(path, 0) + "cannot write snapshot: extra scalar name \"" + name +
                             "\" is empty or used twice");
        checkSize(path, name.c_str(), values.size(), n);
    }
    if (threads < 1) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));

    const std::string tmp = path + ".tmp";
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw FatalError(where(path, 0) + "cannot open " + tmp + " for writing");
    // zlib's fastest level: at 1.2M particles 0.64 s against 1.1-1.5 s at VTK's default (5), the file 4 % larger
    // (13.1 against 12.6 MB); level 9 took 12.9 s for 12.5 MB (this workstation, 2026-12-17, NOTES).
    const int level = 1;
    auto array = [&](const char* type, const std::string& name, int components, const void* data, std::size_t bytes,
                     const char* indent, const std::string& count = "") {
        out << indent << "<DataArray type=\"" << type << "\" Name=\"" << xmlEscaped(name) << "\"";
        if (components > 1) out << " NumberOfComponents=\"" << components << "\"";
        out << count << " format=\"binary\">\n" << indent << "  ";
        writeInlineCompressed(out, data, bytes, level, threads);
        out << "\n" << indent << "</DataArray>\n";
    };
    auto doubles = [&](const std::string& name, int components, const std::vector<double>& v, const char* indent) {
        array("Float64", name, components, v.data(), v.size() * sizeof(double), indent);
    };
    auto ints = [&](const std::string& name, const std::vector<int>& v, const char* indent) {
        array("Int32", name, 1, v.data(), v.size() * sizeof(int), indent);
    };
    // One vertex a particle (without cells ParaView's surface and points representations draw nothing for a
    // polydata), in 32-bit offsets and connectivity where the count allows; XML format 0.1 lists each cell's end.
    const bool narrow = n < std::size_t(std::numeric_limits<std::int32_t>::max());
    auto indicesOf = [&](auto zero, const char* type, const char* name, std::size_t first) {
        std::vector<decltype(zero)> v(n);
        std::iota(v.begin(), v.end(), static_cast<decltype(zero)>(first));
        array(type, name, 1, v.data(), n * sizeof(zero), "        ");
    };
    auto indices = [&](const char* name, std::size_t first) {
        if (narrow) indicesOf(std::int32_t{0}, "Int32", name, first);
        else indicesOf(std::int64_t{0}, "Int64", name, first);
    };

    // A failure part way (zlib's) leaves no temporary behind and names the file.
    try {
        out << "<?xml version=\"1.0\"?>\n"
               "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\" header_type=\"UInt32\" "
               "compressor=\"vtkZLibDataCompressor\">\n"
               "  <PolyData>\n"
               "    <FieldData>\n";
        // "TimeValue" is the field-data name VTK/ParaView use for a dataset's time, so a single .vtp opened
        // without its .pvd still shows the right time.
        array("Float64", "TimeValue", 1, &s.time, sizeof(double), "      ", " NumberOfTuples=\"1\"");
        out << "    </FieldData>\n"
            << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"" << n
            << "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
            << "      <PointData>\n";
        doubles("velocity", 3, s.velocity, "        ");
        doubles("density", 1, s.density, "        ");
        doubles("pressure", 1, s.pressure, "        ");
        ints("kind", s.kind, "        ");
        ints("id", s.id, "        ");
        for (const auto& [name, values] : s.extraScalars) doubles(name, 1, values, "        ");
        out << "      </PointData>\n"
               "      <CellData>\n"
               "      </CellData>\n"
               "      <Points>\n";
        doubles("Points", 3, s.position, "        ");
        out << "      </Points>\n"
               "      <Verts>\n";
        indices("connectivity", 0);
        indices("offsets", 1);
        out << "      </Verts>\n";
        for (const char* cells : {"Lines", "Strips", "Polys"}) {
            out << "      <" << cells << ">\n";
            array("Int32", "connectivity", 1, nullptr, 0, "        ");
            array("Int32", "offsets", 1, nullptr, 0, "        ");
            out << "      </" << cells << ">\n";
        }
        out << "    </Piece>\n"
               "  </PolyData>\n"
               "</VTKFile>\n";
    } catch (const FatalError& e) {
        out.close();
        std::remove(tmp.c_str());
        throw FatalError(where(path, 0) + "cannot write VTK file: " + e.what());
    }
    out.close();
    if (!out) {
        std::remove(tmp.c_str());
        throw FatalError(where(path, 0) + "cannot write VTK file " + tmp);
    }
    commit(tmp, path);
}

double vtpBytesEstimate(double particles, int dimension) {
    const double varying = 2 * dimension * sizeof(double) + 2 * sizeof(double) + sizeof(int);
    return 4096 + particles * varying * 4 / 3;   // 4 base64 characters for 3 bytes, a few kB of XML
}

void writePvd(const std::string& path, const std::vector<PvdEntry>& series) {
    const std::string tmp = path + ".tmp";
    {
        std::ofstream out(tmp);
        if (!out) throw FatalError(where(path, 0) + "cannot open " + tmp + " for writing");
        out << "<?xml version=\"1.0\"?>\n"
               "<VTKFile type=\"Collection\" version=\"0.1\">\n"
               "  <Collection>\n";
        for (const PvdEntry& e : series) {
            char timestep[32];
            std::snprintf(timestep, sizeof timestep, "%.10g", e.time);
            out << "    <DataSet timestep=\"" << timestep << "\" group=\"\" part=\"" << e.part << "\" file=\""
                << xmlEscaped(e.file) << "\"/>\n";
        }
        out << "  </Collection>\n"
               "</VTKFile>\n";
        out.close();
        if (!out) {
            std::remove(tmp.c_str());
            throw FatalError(where(path, 0) + "cannot write " + tmp);
        }
    }
    commit(tmp, path);
}

ParticleSnapshot readVtp(const std::string& path) {
    // Checked before VTK so that the commonest failure gets a plain message rather than VTK's
    // source-file/line report.
    if (!std::ifstream(path)) throw FatalError(where(path, 0) + "cannot open VTK file");

    auto reader = Ptr<vtkXMLPolyDataReader>::New();
    ErrorCatcher errors(reader);
    reader->SetFileName(path.c_str());
    reader->Update();
    vtkPolyData* poly = reader->GetOutput();
    if (errors.failed() || !poly)
        throw FatalError(where(path, 0) + "cannot read VTK polydata" + errors.detail());
    const vtkIdType n = poly->GetNumberOfPoints();
    if (n == 0) throw FatalError(where(path, 0) + "VTK file has no points");

    vtkPointData* pd = poly->GetPointData();
    vtkDataArray* velocity = requiredArray(path, pd, "velocity", 3);
    vtkDataArray* density = requiredArray(path, pd, "density", 1);
    vtkDataArray* pressure = requiredArray(path, pd, "pressure", 1);
    vtkDataArray* kind = requiredArray(path, pd, "kind", 1);
    vtkDataArray* id = requiredArray(path, pd, "id", 1);

    ParticleSnapshot s;
    s.position.resize(3 * n);
    s.velocity.resize(3 * n);
    s.density.resize(n);
    s.pressure.resize(n);
    s.kind.resize(n);
    s.id.resize(n);
    s.dimension = 2;
    for (vtkIdType i = 0; i < n; ++i) {
        poly->GetPoint(i, &s.position[3 * i]);
        velocity->GetTuple(i, &s.velocity[3 * i]);
        if (s.position[3 * i + 2] != 0) s.dimension = 3;
        s.density[i] = density->GetComponent(i, 0);
        s.pressure[i] = pressure->GetComponent(i, 0);
        s.kind[i] = static_cast<int>(kind->GetComponent(i, 0));
        s.id[i] = static_cast<int>(id->GetComponent(i, 0));
    }

    const std::set<std::string> standard(std::begin(standardArrays), std::end(standardArrays));
    for (int a = 0; a < pd->GetNumberOfArrays(); ++a) {
        vtkDataArray* array = pd->GetArray(a);
        if (!array || !array->GetName() || standard.count(array->GetName()) || array->GetNumberOfComponents() != 1)
            continue;
        std::vector<double> values(n);
        for (vtkIdType i = 0; i < n; ++i) values[i] = array->GetComponent(i, 0);
        s.extraScalars.emplace_back(array->GetName(), std::move(values));
    }

    if (vtkDataArray* time = poly->GetFieldData()->GetArray("TimeValue"); time && time->GetNumberOfTuples() > 0)
        s.time = time->GetComponent(0, 0);
    return s;
}

} // namespace sph
