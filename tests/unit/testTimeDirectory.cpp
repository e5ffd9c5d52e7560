#include "io/TimeDirectory.hpp"

#include "case/CaseError.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <vtkNew.h>
#include <vtkObject.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <bit>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <sstream>

namespace sluice {
namespace {

namespace fs = std::filesystem;

class TimeDirectoryTest : public ::testing::Test {
protected:
    void SetUp() override {
        std::string pattern = (fs::temp_directory_path() / "sluiceTimeDirectory.XXXXXX").string();
        ASSERT_NE(mkdtemp(pattern.data()), nullptr);
        caseDir = pattern;
    }
    void TearDown() override { fs::remove_all(caseDir); }

    fs::path caseDir;
};

// Any finite double, drawn from the bit patterns so that every exponent and the last mantissa bit are exercised.
double randomDouble(std::mt19937_64& rng) {
    for (;;) {
        const double x = std::bit_cast<double>(rng());
        if (std::isfinite(x)) return x;
    }
}

template <int D> Vec<D> randomVec(std::mt19937_64& rng) {
    Vec<D> v;
    for (int k = 0; k < D; ++k) v[k] = randomDouble(rng);
    return v;
}

template <int D> TimeState<D> randomState(std::size_t n, std::size_t nFluid, bool withGrid) {
    std::mt19937_64 rng(1234 + D);
    TimeState<D> s;
    s.info = {randomDouble(rng), static_cast<long>(rng() >> 2), randomDouble(rng)};
    Particles<D>& P = s.particles;
    P.layOut(nFluid, n - nFluid);
    for (std::size_t i = 0; i < n; ++i) {
        P.pos[i] = randomVec<D>(rng);
        P.vel[i] = randomVec<D>(rng);
        P.acc[i] = randomVec<D>(rng);
        P.rho[i] = randomDouble(rng);
        P.p[i] = randomDouble(rng);
        P.mass[i] = randomDouble(rng);
        P.drho[i] = randomDouble(rng);
        P.id[i] = static_cast<std::int64_t>(rng());   // the whole 64-bit range: must not pass through a double
        P.material[i] = static_cast<std::int32_t>(rng());
    }
    if (n > 0) {   // values that a text or float path would lose
        P.p[0] = -0.0;
        P.rho[0] = std::numeric_limits<double>::denorm_min();
        P.mass[0] = std::numeric_limits<double>::max();
        P.drho[0] = std::bit_cast<double>(0x7ff8'0000'dead'beefULL);   // a NaN with a payload
    }
    if (withGrid) {
        Box<D> g;
        for (int k = 0; k < D; ++k) {
            g.lo[k] = -std::abs(randomDouble(rng)) * 1e-300;
            g.hi[k] = std::abs(randomDouble(rng)) + 1;
            g.periodic[k] = k == 1;
        }
        s.grid = g;
    }
    return s;
}

template <class T> void expectSameBits(const std::vector<T>& a, const std::vector<T>& b, const char* name) {
    ASSERT_EQ(a.size(), b.size()) << name;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if constexpr (std::is_same_v<T, double>)
            EXPECT_EQ(std::bit_cast<std::uint64_t>(a[i]), std::bit_cast<std::uint64_t>(b[i])) << name << " " << i;
        else
            EXPECT_EQ(a[i], b[i]) << name << " " << i;
    }
}

template <int D>
void expectSameBits(const std::vector<Vec<D>>& a, const std::vector<Vec<D>>& b, const char* name) {
    ASSERT_EQ(a.size(), b.size()) << name;
    for (std::size_t i = 0; i < a.size(); ++i)
        for (int k = 0; k < D; ++k)
            EXPECT_EQ(std::bit_cast<std::uint64_t>(a[i][k]), std::bit_cast<std::uint64_t>(b[i][k]))
                << name << " " << i << " " << k;
}

template <int D> void expectSameState(const TimeState<D>& a, const TimeState<D>& b) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a.info.time), std::bit_cast<std::uint64_t>(b.info.time));
    EXPECT_EQ(a.info.step, b.info.step);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a.info.deltaT), std::bit_cast<std::uint64_t>(b.info.deltaT));
    const Particles<D>&P = a.particles, &Q = b.particles;
    EXPECT_EQ(P.nFluid, Q.nFluid);
    expectSameBits<D>(P.pos, Q.pos, "pos");
    expectSameBits<D>(P.vel, Q.vel, "vel");
    expectSameBits<D>(P.acc, Q.acc, "acc");
    expectSameBits(P.rho, Q.rho, "rho");
    expectSameBits(P.p, Q.p, "p");
    expectSameBits(P.mass, Q.mass, "mass");
    expectSameBits(P.drho, Q.drho, "drho");
    expectSameBits(P.id, Q.id, "id");
    expectSameBits(P.material, Q.material, "material");
    ASSERT_EQ(a.grid.has_value(), b.grid.has_value());
    if (a.grid) {
        for (int k = 0; k < D; ++k) {
            EXPECT_EQ(std::bit_cast<std::uint64_t>(a.grid->lo[k]), std::bit_cast<std::uint64_t>(b.grid->lo[k]));
            EXPECT_EQ(std::bit_cast<std::uint64_t>(a.grid->hi[k]), std::bit_cast<std::uint64_t>(b.grid->hi[k]));
        }
        EXPECT_EQ(a.grid->periodic, b.grid->periodic);
    }
}

std::string readText(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

void writeBytes(const fs::path& file, const std::string& bytes) {
    std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
}

// Reads a written particles.vtp with VTK, lets `change` spoil it, and writes it back.
void rewriteVtp(const fs::path& file, const std::function<void(vtkPolyData*)>& change) {
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(file.c_str());
    reader->Update();
    vtkNew<vtkPolyData> poly;
    poly->DeepCopy(reader->GetOutput());
    change(poly);
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetFileName(file.c_str());
    writer->SetInputData(poly);
    ASSERT_EQ(writer->Write(), 1);
}

// The read must fail with one line of ours that contains `mustName`, and VTK must print nothing.
template <int D> void expectReadFails(const fs::path& dir, const std::string& mustName) {
    testing::internal::CaptureStderr();
    std::string message;
    try {
        readTimeDirectory<D>(dir);
    } catch (const CaseError& e) {
        message = e.what();
    }
    const std::string printed = testing::internal::GetCapturedStderr();
    ASSERT_FALSE(message.empty()) << "no CaseError for " << dir;
    EXPECT_NE(message.find(mustName), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_EQ(printed, "");
}

template <int D> void roundTrip(const fs::path& caseDir) {
    const TimeState<D> written = randomState<D>(57, 40, true);
    writeTimeDirectory(caseDir, "0.25", written);
    EXPECT_FALSE(fs::exists(caseDir / "0.25.tmp"));
    expectSameState(written, readTimeDirectory<D>(caseDir / "0.25"));
}

TEST_F(TimeDirectoryTest, RoundTrip2DIsBitExactAndKeepsOrderAndGrid) { roundTrip<2>(caseDir); }
TEST_F(TimeDirectoryTest, RoundTrip3DIsBitExactAndKeepsOrderAndGrid) { roundTrip<3>(caseDir); }

TEST_F(TimeDirectoryTest, TimeWithoutGridReadsBackWithoutGrid) {
    const TimeState<2> written = randomState<2>(10, 10, false);
    writeTimeDirectory(caseDir, "0", written);
    const TimeState<2> read = readTimeDirectory<2>(caseDir / "0");
    EXPECT_FALSE(read.grid.has_value());
    expectSameState(written, read);
}

TEST_F(TimeDirectoryTest, OnlyWallParticlesOrNoneRoundTrip) {
    writeTimeDirectory(caseDir, "0", randomState<3>(5, 0, false));
    EXPECT_EQ(readTimeDirectory<3>(caseDir / "0").particles.nWall(), 5u);
    writeTimeDirectory(caseDir, "1", randomState<3>(0, 0, false));
    EXPECT_EQ(readTimeDirectory<3>(caseDir / "1").particles.size(), 0u);
}

TEST_F(TimeDirectoryTest, TimeFileIsCommentedYaml) {
    TimeState<2> s = randomState<2>(3, 2, true);
    s.info = {0.05, 7, 1e-4};
    writeTimeDirectory(caseDir, "0.05", s);
    const std::string text = readText(caseDir / "0.05" / "time");
    EXPECT_EQ(text.substr(0, text.find('\n')), "# 0.05/time: time metadata of a written time");
    EXPECT_NE(text.find("\ntime: 0.050000000000000003\n"), std::string::npos) << text;
    EXPECT_NE(text.find("\nstep: 7\n"), std::string::npos) << text;
    EXPECT_NE(text.find("\nnFluid: 2\nnWall: 1\n"), std::string::npos) << text;
    EXPECT_NE(text.find("\nperiodic: [false, true]\n"), std::string::npos) << text;
}

TEST_F(TimeDirectoryTest, WritingReplacesAnOldTimeAndAStaleTmp) {
    writeTimeDirectory(caseDir, "1", randomState<2>(20, 10, true));
    fs::create_directories(caseDir / "1.tmp" / "junk");
    fs::create_directories(caseDir / "1" / "leftover");
    const TimeState<2> second = randomState<2>(4, 1, false);
    writeTimeDirectory(caseDir, "1", second);
    EXPECT_FALSE(fs::exists(caseDir / "1.tmp"));
    EXPECT_FALSE(fs::exists(caseDir / "1" / "leftover"));
    expectSameState(second, readTimeDirectory<2>(caseDir / "1"));
    EXPECT_FALSE(fs::exists(caseDir / "particles.pvd"));   // the series is the caller's to write
}

TEST(TimeDirectory, TimeNameUsesShortestOfPrecisionDigits) {
    EXPECT_EQ(timeName(0.05, 6), "0.05");
    EXPECT_EQ(timeName(1, 6), "1");
    EXPECT_EQ(timeName(0, 6), "0");
    EXPECT_EQ(timeName(-0.0, 6), "0");
    EXPECT_EQ(timeName(1.25, 6), "1.25");
    EXPECT_EQ(timeName(0.1 + 0.2, 6), "0.3");
    EXPECT_EQ(timeName(123.456789, 4), "123.5");
    EXPECT_EQ(timeName(2.5e-5, 6), "2.5e-05");
}

TEST_F(TimeDirectoryTest, ListTimesSkipsTmpAndNonNumericAndSortsByValue) {
    for (const char* d : {"10", "2", "0", "0.5", "1e-3", "10.tmp", "0.5.tmp", "system", "constant", "1x", "nan"})
        fs::create_directory(caseDir / d);
    writeBytes(caseDir / "3", "a file, not a time");
    const auto times = listTimes(caseDir);
    std::vector<std::string> names;
    for (const auto& [value, name] : times) names.push_back(name);
    EXPECT_EQ(names, (std::vector<std::string>{"0", "1e-3", "0.5", "2", "10"}));
    EXPECT_EQ(times[1].first, 1e-3);
    EXPECT_EQ(times[4].first, 10.0);
}

TEST_F(TimeDirectoryTest, ListTimesOfAMissingCaseThrows) {
    EXPECT_THROW(listTimes(caseDir / "missing"), CaseError);
}

TEST_F(TimeDirectoryTest, WriteSeriesListsWrittenTimesInOrder) {
    for (const char* t : {"10", "0", "2", "0.1"}) writeTimeDirectory(caseDir, t, randomState<2>(3, 2, false));
    fs::create_directory(caseDir / "5");                 // a time without particles is left out
    writeTimeDirectory(caseDir, "7", randomState<2>(3, 2, false));
    fs::rename(caseDir / "7", caseDir / "7.tmp");        // and so is one being written
    writeSeries(caseDir);
    std::string expected = "<?xml version=\"1.0\"?>\n"
                           "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                           "  <Collection>\n";
    for (const char* t : {"0", "0.1", "2", "10"})
        expected += std::string(R"(    <DataSet timestep=")") + t + R"(" group="" part="0" file=")" + t +
                    "/particles.vtp\"/>\n";
    expected += "  </Collection>\n</VTKFile>\n";
    EXPECT_EQ(readText(caseDir / "particles.pvd"), expected);
    EXPECT_FALSE(fs::exists(caseDir / "particles.pvd.tmp"));
}

TEST_F(TimeDirectoryTest, TruncatedParticleFileThrowsCaseErrorNamingIt) {
    writeTimeDirectory(caseDir, "1", randomState<3>(300, 200, true));
    const fs::path vtp = caseDir / "1" / "particles.vtp";
    const std::string whole = readText(vtp);
    // Halfway cuts the binary data; the other cuts land in the XML header and at the start of the data.
    for (double fraction : {0.5, 0.05, 0.2, 0.9}) {
        writeBytes(vtp, whole.substr(0, static_cast<std::size_t>(fraction * static_cast<double>(whole.size()))));
        SCOPED_TRACE(fraction);
        expectReadFails<3>(caseDir / "1", vtp.string());
    }
}

// VTK reports a short read only through its (global) warning display; with it off, the reader just leaves the
// data set empty, and the error would be a misleading one.
TEST_F(TimeDirectoryTest, TruncatedParticleFileGivesTheSameErrorWithVtkWarningsSwitchedOff) {
    writeTimeDirectory(caseDir, "1", randomState<2>(300, 200, true));
    const fs::path vtp = caseDir / "1" / "particles.vtp";
    const std::string whole = readText(vtp);
    writeBytes(vtp, whole.substr(0, whole.size() / 2));
    const auto message = [&] {
        try {
            readTimeDirectory<2>(caseDir / "1");
        } catch (const CaseError& e) {
            return std::string(e.what());
        }
        return std::string("no CaseError");
    };
    const std::string heard = message();
    vtkObject::GlobalWarningDisplayOff();
    EXPECT_EQ(message(), heard);
    EXPECT_EQ(vtkObject::GetGlobalWarningDisplay(), 0);   // and left as it was
    vtkObject::GlobalWarningDisplayOn();
}

TEST_F(TimeDirectoryTest, EmptyParticleFileThrowsCaseErrorNamingIt) {
    writeTimeDirectory(caseDir, "1", randomState<2>(5, 3, true));
    writeBytes(caseDir / "1" / "particles.vtp", "");
    expectReadFails<2>(caseDir / "1", (caseDir / "1" / "particles.vtp").string());
}

TEST_F(TimeDirectoryTest, MissingDirectoryThrowsCaseErrorNamingIt) {
    expectReadFails<2>(caseDir / "0.5", (caseDir / "0.5").string());
}

TEST_F(TimeDirectoryTest, TextFileNamedParticlesVtpThrowsCaseErrorNamingIt) {
    writeTimeDirectory(caseDir, "1", randomState<2>(5, 3, true));
    writeBytes(caseDir / "1" / "particles.vtp", "x y z\n1 2 3\n4 5 6\n");
    expectReadFails<2>(caseDir / "1", (caseDir / "1" / "particles.vtp").string());
}

TEST_F(TimeDirectoryTest, MissingTimeFileThrowsCaseErrorNamingIt) {
    writeTimeDirectory(caseDir, "1", randomState<2>(5, 3, true));
    fs::remove(caseDir / "1" / "time");
    expectReadFails<2>(caseDir / "1", (caseDir / "1" / "time").string());
}

// A header that declares a million times more particles than the file holds would make VTK allocate them all.
TEST_F(TimeDirectoryTest, HugeHeaderIsRefusedBeforeAllocating) {
    writeTimeDirectory(caseDir, "1", randomState<3>(300, 200, false));
    const fs::path vtp = caseDir / "1" / "particles.vtp";
    std::string text = readText(vtp);
    const auto at = text.find("NumberOfPoints=\"") + 16;
    text.replace(at, text.find('"', at) - at, "100000000000000");
    writeBytes(vtp, text);
    try {
        (void)readTimeDirectory<3>(caseDir / "1");
        FAIL() << "a huge header was read";
    } catch (const CaseError& e) {
        EXPECT_EQ(std::string(e.what()), fmt::format("{}: the header declares 100000000000000 particles, but the file "
                                                     "holds only {} bytes", vtp.string(), text.size()));
    }
}

// Flat 3-D particles (z = 0 everywhere) are caught by the dimension the time file records.
TEST_F(TimeDirectoryTest, TwoDimensionalParticlesReadAs3DThrowWithTheDimensions) {
    writeTimeDirectory(caseDir, "1", randomState<2>(5, 3, false));
    try {
        (void)readTimeDirectory<3>(caseDir / "1");
        FAIL() << "2-D particles were read as 3-D";
    } catch (const CaseError& e) {
        EXPECT_EQ(std::string(e.what()), (caseDir / "1" / "time").string() +
                                             ":2: key 'dimension': these particles are 2-D, but constant/"
                                             "physicalProperties says 3-D");
    }
}

TEST_F(TimeDirectoryTest, ThreeDimensionalParticlesReadAs2DThrow) {
    writeTimeDirectory(caseDir, "1", randomState<3>(5, 3, false));
    expectReadFails<2>(caseDir / "1", (caseDir / "1" / "particles.vtp").string());
}

TEST_F(TimeDirectoryTest, NFluidInconsistentWithKindThrows) {
    writeTimeDirectory(caseDir, "1", randomState<2>(5, 3, false));
    std::string text = readText(caseDir / "1" / "time");
    text.replace(text.find("nFluid: 3"), 9, "nFluid: 4");
    writeBytes(caseDir / "1" / "time", text);
    expectReadFails<2>(caseDir / "1", (caseDir / "1" / "particles.vtp").string());
}

// A particle's kind, not its place in the file, makes it fluid: a file may list fluid after walls, and the
// reader stores the fluid first, every array moving with its particle.
TEST_F(TimeDirectoryTest, FluidAfterWallIsStoredFirst) {
    const TimeState<2> written = randomState<2>(5, 3, false);
    writeTimeDirectory(caseDir, "1", written);
    rewriteVtp(caseDir / "1" / "particles.vtp", [](vtkPolyData* poly) {
        auto* kind = vtkUnsignedCharArray::SafeDownCast(poly->GetPointData()->GetArray("kind"));
        kind->SetValue(0, 1);   // still three fluid particles, but one after a wall
        kind->SetValue(3, 0);
    });
    const auto read = readTimeDirectory<2>(caseDir / "1");
    const auto& P = read.particles;
    ASSERT_EQ(P.nFluid, 3u);
    const std::vector<std::size_t> from = {1, 2, 3, 0, 4};   // the written particle each stored one is
    for (std::size_t i = 0; i < P.size(); ++i) {
        EXPECT_EQ(P.kind[i], i < 3 ? Kind::fluid : Kind::wall);
        EXPECT_EQ(P.id[i], written.particles.id[from[i]]);
        EXPECT_EQ(P.pos[i], written.particles.pos[from[i]]);
        EXPECT_EQ(P.rho[i], written.particles.rho[from[i]]);
        EXPECT_EQ(P.material[i], written.particles.material[from[i]]);
    }
}

TEST_F(TimeDirectoryTest, MissingArrayThrowsNamingIt) {
    writeTimeDirectory(caseDir, "1", randomState<2>(5, 3, false));
    rewriteVtp(caseDir / "1" / "particles.vtp",
               [](vtkPolyData* poly) { poly->GetPointData()->RemoveArray("drhodt"); });
    expectReadFails<2>(caseDir / "1", "drhodt");
}

TEST_F(TimeDirectoryTest, WritingIntoANonWritableLocationThrows) {
    // A regular file where a directory should be stops even root.
    const fs::path file = caseDir / "notADirectory";
    writeBytes(file, "");
    const auto expectThrowNaming = [&](const std::function<void()>& write) {
        try {
            write();
            ADD_FAILURE() << "no exception";
        } catch (const std::runtime_error& e) {
            EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
        }
    };
    expectThrowNaming([&] { writeTimeDirectory(file / "case", "0", randomState<2>(3, 2, false)); });
    expectThrowNaming([&] { writeFileAtomically(file / "particles.pvd", "text"); });
    expectThrowNaming([&] { writeSeries(file); });
}

} // namespace
} // namespace sluice
