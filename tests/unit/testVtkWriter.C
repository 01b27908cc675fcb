// VTK output: the .vtp must be readable by VTK's own reader with the documented arrays, be inline
// binary (ParaView 5.11 on Debian 12 reads appended-mode files as empty), be written atomically, and
// fail with a FatalError naming the file.
#include "vtkio/VtkWriter.H"

#include "core/FatalError.H"

#include <gtest/gtest.h>

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLPolyDataReader.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace fs = std::filesystem;

namespace {

// A fresh folder per test, so tests cannot see each other's files and can run in parallel.
class VtkWriterTest : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir = fs::temp_directory_path() /
              ("sphVtkWriter_" + std::to_string(::getpid()) + "_" + info->name());
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }
    std::string file(const std::string& name) const { return (dir / name).string(); }

    fs::path dir;
};

// Five particles of all three kinds with a distinct value in every slot, so any mix-up of arrays,
// components or particle order shows.
sph::ParticleSnapshot sample() {
    sph::ParticleSnapshot s;
    s.dimension = 2;
    s.time = 0.125;
    for (int i = 0; i < 5; ++i) {
        s.position.insert(s.position.end(), {0.1 * i + 0.01, 0.2 * i + 0.02, 0.0});
        s.velocity.insert(s.velocity.end(), {1.0 + i, -2.0 - i, 0.5 * i});
        s.density.push_back(1000.0 + 1.5 * i);
        s.pressure.push_back(-50.0 + 10.25 * i);
        s.kind.push_back(i < 3 ? 0 : (i == 3 ? 1 : 2));
        s.id.push_back(100 + 7 * i);
    }
    s.extraScalars.push_back({"freeSurface", {0.0, 1.0, 0.0, 1.0, 0.5}});
    return s;
}

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

} // namespace

TEST_F(VtkWriterTest, VtkReaderSeesPointsVerticesAndArrays) {
    const auto s = sample();
    const std::string path = file("snap.vtp");
    sph::writeVtp(path, s);

    auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    reader->SetFileName(path.c_str());
    reader->Update();
    vtkPolyData* poly = reader->GetOutput();
    ASSERT_EQ(poly->GetNumberOfPoints(), 5);
    EXPECT_EQ(poly->GetPoints()->GetDataType(), VTK_DOUBLE);
    EXPECT_EQ(poly->GetVerts()->GetNumberOfCells(), 5);
    EXPECT_EQ(poly->GetNumberOfCells(), 5);

    vtkPointData* pd = poly->GetPointData();
    ASSERT_EQ(pd->GetNumberOfArrays(), 6);
    const std::vector<std::pair<std::string, int>> expected = {
        {"velocity", 3}, {"density", 1}, {"pressure", 1}, {"kind", 1}, {"id", 1}, {"freeSurface", 1}};
    for (const auto& [name, components] : expected) {
        vtkDataArray* array = pd->GetArray(name.c_str());
        ASSERT_NE(array, nullptr) << name;
        EXPECT_EQ(array->GetNumberOfComponents(), components) << name;
        EXPECT_EQ(array->GetNumberOfTuples(), 5) << name;
    }
    EXPECT_EQ(pd->GetArray("kind")->GetDataType(), VTK_INT);
    EXPECT_EQ(pd->GetArray("id")->GetDataType(), VTK_INT);
    EXPECT_EQ(pd->GetArray("density")->GetDataType(), VTK_DOUBLE);

    for (vtkIdType i = 0; i < 5; ++i) {
        double p[3];
        poly->GetPoint(i, p);
        for (int c = 0; c < 3; ++c) {
            EXPECT_EQ(p[c], s.position[3 * i + c]);
            EXPECT_EQ(pd->GetArray("velocity")->GetComponent(i, c), s.velocity[3 * i + c]);
        }
        EXPECT_EQ(pd->GetArray("density")->GetComponent(i, 0), s.density[i]);
        EXPECT_EQ(pd->GetArray("pressure")->GetComponent(i, 0), s.pressure[i]);
        EXPECT_EQ(pd->GetArray("kind")->GetComponent(i, 0), s.kind[i]);
        EXPECT_EQ(pd->GetArray("id")->GetComponent(i, 0), s.id[i]);
        EXPECT_EQ(pd->GetArray("freeSurface")->GetComponent(i, 0), s.extraScalars[0].second[i]);
    }
    EXPECT_FALSE(fs::exists(path + ".tmp"));
}

TEST_F(VtkWriterTest, FileIsInlineCompressedBinaryNotAppended) {
    const std::string path = file("snap.vtp");
    sph::writeVtp(path, sample());
    const std::string text = slurp(path);
    EXPECT_NE(text.find("format=\"binary\""), std::string::npos);
    EXPECT_EQ(text.find("format=\"appended\""), std::string::npos);
    EXPECT_EQ(text.find("<AppendedData"), std::string::npos);
    EXPECT_NE(text.find("vtkZLibDataCompressor"), std::string::npos);
}

// Every value of a snapshot read back, exactly.
void expectSameValues(const sph::ParticleSnapshot& r, const sph::ParticleSnapshot& s) {
    EXPECT_EQ(r.time, s.time);
    EXPECT_EQ(r.position, s.position);
    EXPECT_EQ(r.velocity, s.velocity);
    EXPECT_EQ(r.density, s.density);
    EXPECT_EQ(r.pressure, s.pressure);
    EXPECT_EQ(r.kind, s.kind);
    EXPECT_EQ(r.id, s.id);
    EXPECT_EQ(r.extraScalars, s.extraScalars);
}

TEST_F(VtkWriterTest, ReadVtpRoundTripsEverything) {
    const auto s = sample();
    const std::string path = file("snap.vtp");
    sph::writeVtp(path, s);
    const auto r = sph::readVtp(path);
    EXPECT_EQ(r.dimension, 2);
    expectSameValues(r, s);
}

TEST_F(VtkWriterTest, ReadVtpSetsDimensionThreeWhenAnyZIsNonZero) {
    auto s = sample();
    s.extraScalars.clear();
    s.position[3 * 4 + 2] = 1e-3;
    const std::string path = file("snap3d.vtp");
    sph::writeVtp(path, s);
    const auto r = sph::readVtp(path);
    EXPECT_EQ(r.dimension, 3);
    EXPECT_TRUE(r.extraScalars.empty());
}

TEST_F(VtkWriterTest, PvdParsesAndListsEveryFileAndTimestep) {
    const std::vector<sph::PvdEntry> series = {
        {0.0, "VTK/case_0.vtp"}, {0.1234567891, "VTK/case_1.vtp", 1}, {2.5, "VTK/case_2.vtp", 2}};
    const std::string path = file("case.pvd");
    sph::writePvd(path, series);
    EXPECT_FALSE(fs::exists(path + ".tmp"));

    auto parser = vtkSmartPointer<vtkXMLDataParser>::New();
    parser->SetFileName(path.c_str());
    ASSERT_EQ(parser->Parse(), 1);
    vtkXMLDataElement* root = parser->GetRootElement();
    ASSERT_NE(root, nullptr);
    EXPECT_STREQ(root->GetName(), "VTKFile");
    EXPECT_STREQ(root->GetAttribute("type"), "Collection");
    vtkXMLDataElement* collection = root->FindNestedElementWithName("Collection");
    ASSERT_NE(collection, nullptr);
    ASSERT_EQ(collection->GetNumberOfNestedElements(), 3);
    for (int i = 0; i < 3; ++i) {
        vtkXMLDataElement* entry = collection->GetNestedElement(i);
        EXPECT_STREQ(entry->GetName(), "DataSet");
        EXPECT_STREQ(entry->GetAttribute("file"), series[i].file.c_str());
        double t = -1;
        ASSERT_EQ(entry->GetScalarAttribute("timestep", t), 1);
        EXPECT_DOUBLE_EQ(t, series[i].time);
        int part = -1;
        ASSERT_EQ(entry->GetScalarAttribute("part", part), 1);
        EXPECT_EQ(part, series[i].part);
    }
    EXPECT_NE(slurp(path).find("timestep=\"0.1234567891\""), std::string::npos);
}

TEST_F(VtkWriterTest, WritingIntoMissingDirectoryThrowsNamingPath) {
    const std::string path = file("noSuchDir/snap.vtp");
    try {
        sph::writeVtp(path, sample());
        FAIL() << "expected FatalError";
    } catch (const sph::FatalError& e) {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
    const std::string pvd = file("noSuchDir/case.pvd");
    try {
        sph::writePvd(pvd, {{0.0, "a.vtp"}});
        FAIL() << "expected FatalError";
    } catch (const sph::FatalError& e) {
        EXPECT_NE(std::string(e.what()).find(pvd), std::string::npos) << e.what();
    }
}

TEST_F(VtkWriterTest, InconsistentSnapshotThrows) {
    auto s = sample();
    s.density.pop_back();
    EXPECT_THROW(sph::writeVtp(file("bad.vtp"), s), sph::FatalError);
    EXPECT_FALSE(fs::exists(file("bad.vtp")));

    auto clash = sample();
    clash.extraScalars.push_back({"pressure", clash.density});
    EXPECT_THROW(sph::writeVtp(file("clash.vtp"), clash), sph::FatalError);
}

TEST_F(VtkWriterTest, ReadVtpMissingFileThrowsNamingPath) {
    const std::string path = file("missing.vtp");
    try {
        sph::readVtp(path);
        FAIL() << "expected FatalError";
    } catch (const sph::FatalError& e) {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
}

TEST_F(VtkWriterTest, ReadVtpRejectsFileWithoutPoints) {
    const std::string path = file("empty.vtp");
    sph::writeVtp(path, sph::ParticleSnapshot{});
    EXPECT_THROW(sph::readVtp(path), sph::FatalError);

    const std::string junk = file("junk.vtp");
    std::ofstream(junk) << "not a VTK file\n";
    EXPECT_THROW(sph::readVtp(junk), sph::FatalError);
}

// Arrays of many compressed blocks (32 KiB each, the last one partial), compressed on one thread and on three: the
// same bytes either way, and VTK's reader gives back every value.
TEST_F(VtkWriterTest, ArraysOfManyBlocksOnSeveralThreadsReadBackExactly) {
    sph::ParticleSnapshot s;
    s.dimension = 3;
    s.time = 1.5;
    const int n = 10007;
    for (int i = 0; i < n; ++i) {
        s.position.insert(s.position.end(), {std::sin(0.1 * i), std::cos(0.3 * i), 1e-3 * i});
        s.velocity.insert(s.velocity.end(), {0.5 * std::sin(1.7 * i), -0.25 * i, 1.0 / (1 + i)});
        s.density.push_back(1000.0 + std::sin(0.01 * i));
        s.pressure.push_back(-10.0 + 1e-3 * i * i);
        s.kind.push_back(i % 3);
        s.id.push_back(7 * i + 1);
    }
    s.extraScalars.push_back({"freeSurface", std::vector<double>(n, 0.0)});
    for (int i = 0; i < n; i += 5) s.extraScalars[0].second[i] = 1.0;
    const std::string one = file("one.vtp"), three = file("three.vtp");
    sph::writeVtp(one, s, 1);
    sph::writeVtp(three, s, 3);
    EXPECT_EQ(slurp(one), slurp(three));
    expectSameValues(sph::readVtp(three), s);
}
