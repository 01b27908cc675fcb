#include "vtkio/VtkWriter.H"

#include "core/FatalError.H"

#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkTypeInt32Array.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <numeric>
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

// The arrays wrap the snapshot's own values (save = 1: VTK neither copies nor frees them; the snapshot outlives
// the write): a copy of every array was most of sphMakeCase's memory peak at 16.6M particles (NOTES).
Ptr<vtkDoubleArray> doubleArray(const char* name, int components, const std::vector<double>& values) {
    auto array = Ptr<vtkDoubleArray>::New();
    array->SetName(name);
    array->SetNumberOfComponents(components);
    array->SetArray(const_cast<double*>(values.data()), static_cast<vtkIdType>(values.size()), 1);
    return array;
}

// vtkIntArray is written as XML type "Int32", which is what ParaView and readers expect for kind/id.
Ptr<vtkIntArray> intArray(const char* name, const std::vector<int>& values) {
    auto array = Ptr<vtkIntArray>::New();
    array->SetName(name);
    array->SetArray(const_cast<int*>(values.data()), static_cast<vtkIdType>(values.size()), 1);
    return array;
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

void writeVtp(const std::string& path, const ParticleSnapshot& s) {
    const std::size_t n = s.size();
    checkSize(path, "position", s.position.size(), 3 * n);
    checkSize(path, "velocity", s.velocity.size(), 3 * n);
    checkSize(path, "density", s.density.size(), n);
    checkSize(path, "pressure", s.pressure.size(), n);
    checkSize(path, "id", s.id.size(), n);
    // vtkPointData::AddArray silently replaces an array of the same name, so a clash would lose data.
    std::set<std::string> names(std::begin(standardArrays), std::end(standardArrays));
    for (const auto& [name, values] : s.extraScalars) {
        if (name.empty() || !names.insert(name).second)
            throw FatalError(where(path, 0) + "cannot write snapshot: extra scalar name \"" + name +
                             "\" is empty or used twice");
        checkSize(path, name.c_str(), values.size(), n);
    }

    auto points = Ptr<vtkPoints>::New();
    points->SetData(doubleArray("Points", 3, s.position));

    // Without cells ParaView's surface/points representations draw nothing for a polydata. One vertex a
    // particle, in 32-bit offsets and connectivity where the count allows (half the bytes of VTK's default 64).
    auto verts = Ptr<vtkCellArray>::New();
    if (n < std::size_t(std::numeric_limits<int>::max())) {
        auto offsets = Ptr<vtkTypeInt32Array>::New(), connectivity = Ptr<vtkTypeInt32Array>::New();
        offsets->SetNumberOfValues(static_cast<vtkIdType>(n + 1));
        connectivity->SetNumberOfValues(static_cast<vtkIdType>(n));
        std::iota(offsets->GetPointer(0), offsets->GetPointer(0) + n + 1, 0);
        std::iota(connectivity->GetPointer(0), connectivity->GetPointer(0) + n, 0);
        verts->SetData(offsets, connectivity);
    } else {
        verts->AllocateExact(static_cast<vtkIdType>(n), static_cast<vtkIdType>(n));
        for (vtkIdType i = 0; i < static_cast<vtkIdType>(n); ++i) verts->InsertNextCell(1, &i);
    }

    auto poly = Ptr<vtkPolyData>::New();
    poly->SetPoints(points);
    poly->SetVerts(verts);
    vtkPointData* pd = poly->GetPointData();
    pd->AddArray(doubleArray("velocity", 3, s.velocity));
    pd->AddArray(doubleArray("density", 1, s.density));
    pd->AddArray(doubleArray("pressure", 1, s.pressure));
    pd->AddArray(intArray("kind", s.kind));
    pd->AddArray(intArray("id", s.id));
    for (const auto& [name, values] : s.extraScalars) pd->AddArray(doubleArray(name.c_str(), 1, values));

    // "TimeValue" is the field-data name VTK/ParaView use for a dataset's time, so a single .vtp
    // opened without its .pvd still shows the right time.
    const std::vector<double> time{s.time};
    poly->GetFieldData()->AddArray(doubleArray("TimeValue", 1, time));

    const std::string tmp = path + ".tmp";
    auto writer = Ptr<vtkXMLPolyDataWriter>::New();
    ErrorCatcher errors(writer);
    writer->SetFileName(tmp.c_str());
    writer->SetInputData(poly);
    writer->SetDataModeToBinary();
    writer->SetCompressorTypeToZLib();
    // zlib's fastest level: at 1.2M particles 0.64 s against 1.1-1.5 s at VTK's default (5), the file 4 % larger
    // (13.1 against 12.6 MB); level 9 took 12.9 s for 12.5 MB (this workstation, 2026-12-17, NOTES).
    writer->SetCompressionLevel(1);
    if (writer->Write() != 1 || errors.failed()) {
        std::remove(tmp.c_str());
        throw FatalError(where(path, 0) + "cannot write VTK file" + errors.detail());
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
