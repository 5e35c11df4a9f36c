// STL import: files written here (in a temporary folder) read back equal to the built-in
// mesh they came from: exactly for ASCII written with %.17g, to 1e-6 relative for binary
// float32 (whose header starts with "solid", as many exporters' do), and to 1e-15 relative
// after a millimetre scale factor. Every bad file throws InputError naming the file: cannot
// open, truncated binary (with and without a "solid" header), malformed ASCII (with the
// line), zero facets (ASCII and binary), degenerate facets (with the index), a bad scale.
#include "grainlab/io/stl_reader.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "grainlab/boundary/triangle_mesh.hpp"
#include "grainlab/core/errors.hpp"

namespace grainlab::io {
namespace {

using boundary::Triangle;
using boundary::TriangleMesh;

class StlReader : public ::testing::Test {
  protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = std::filesystem::temp_directory_path() /
               fmt::format("grainlab_stl_{}_{}", info->name(), std::random_device{}());
        std::filesystem::create_directories(dir_);
    }
    void TearDown() override { std::filesystem::remove_all(dir_); }

    std::string path(const std::string& name) const { return (dir_ / name).string(); }

    std::string write(const std::string& name, const std::string& bytes) const {
        std::ofstream out(path(name), std::ios::binary);
        out << bytes;
        return path(name);
    }

    std::filesystem::path dir_;
};

std::string ascii_stl(const std::vector<Triangle>& facets, double scale = 1.0) {
    std::string text = "solid grainlab test\n";
    for (const Triangle& t : facets) {
        text += "  facet normal 0 0 0\n    outer loop\n";
        for (const Vec3& v : {t.a, t.b, t.c})
            text += fmt::format("      vertex {:.17g} {:.17g} {:.17g}\n", v.x * scale, v.y * scale,
                                v.z * scale);
        text += "    endloop\n  endfacet\n";
    }
    return text + "endsolid grainlab test\n";
}

void append_u32(std::string& bytes, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) bytes.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}

std::string binary_stl(const std::vector<Triangle>& facets, const std::string& header) {
    std::string bytes = header;
    bytes.resize(80, ' ');
    append_u32(bytes, static_cast<std::uint32_t>(facets.size()));
    for (const Triangle& t : facets) {
        for (int i = 0; i < 3; ++i) append_u32(bytes, 0);  // normal, ignored by the reader
        for (const Vec3& v : {t.a, t.b, t.c})
            for (double x : {v.x, v.y, v.z})
                append_u32(bytes, std::bit_cast<std::uint32_t>(static_cast<float>(x)));
        bytes += std::string(2, '\0');  // attribute byte count
    }
    return bytes;
}

std::vector<Triangle> reference_box() {
    return TriangleMesh::box_faces({0.1, -0.2, 0.3}, {1.7, 2.9, 3.1 + 1.0 / 3.0});
}

void expect_same(const std::vector<Triangle>& read, const std::vector<Triangle>& expected,
                 double relative) {
    ASSERT_EQ(read.size(), expected.size());
    for (std::size_t k = 0; k < read.size(); ++k) {
        const Vec3 got[3] = {read[k].a, read[k].b, read[k].c};
        const Vec3 want[3] = {expected[k].a, expected[k].b, expected[k].c};
        for (int i = 0; i < 3; ++i)
            for (int axis = 0; axis < 3; ++axis) {
                if (relative == 0.0)
                    EXPECT_EQ(got[i][axis], want[i][axis]) << "facet " << k << " corner " << i;
                else
                    EXPECT_NEAR(got[i][axis], want[i][axis], relative * std::abs(want[i][axis]))
                        << "facet " << k << " corner " << i;
            }
    }
}

// The message of the InputError that read_stl throws, or a failure.
std::string error_of(const std::string& file, double scale = 1.0) {
    try {
        read_stl(file, scale);
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "expected an InputError from " << file;
    return {};
}

TEST_F(StlReader, AsciiReadsBackExactly) {
    const auto box = reference_box();
    const auto read = read_stl(write("box.stl", ascii_stl(box)));
    expect_same(read, box, 0.0);
    const TriangleMesh imported(read), built(box);
    EXPECT_EQ(imported.size(), built.size());
    EXPECT_EQ(imported.vertex_count(), built.vertex_count());
    EXPECT_EQ(imported.total_area(), built.total_area());
    for (std::size_t k = 0; k < built.size(); ++k)
        EXPECT_EQ(imported.facet_normal(k), built.facet_normal(k));
}

TEST_F(StlReader, BinaryWithSolidHeaderReadsBackToFloatPrecision) {
    const auto box = reference_box();
    const auto read = read_stl(write("box.stl", binary_stl(box, "solid exported by a CAD tool")));
    expect_same(read, box, 1e-6);
    const TriangleMesh imported(read), built(box);
    EXPECT_EQ(imported.vertex_count(), 8u);
    EXPECT_NEAR(imported.total_area(), built.total_area(), 1e-6 * built.total_area());
}

TEST_F(StlReader, ScaleConvertsMillimetres) {
    const auto box = reference_box();
    expect_same(read_stl(write("mm.stl", ascii_stl(box, 1000.0)), 1e-3), box, 1e-15);
}

TEST_F(StlReader, AcceptsUppercaseSignedExponentsAndSeveralSolids) {
    const std::string text =
        "SOLID one\nFACET NORMAL 0 0 1\nOUTER LOOP\nVERTEX +0e+00 0 0\nVERTEX 1.0E+0 0 0\n"
        "VERTEX 0 1 0\nENDLOOP\nENDFACET\nENDSOLID one\n"
        "solid two\nfacet normal 0 0 1\nouter loop\nvertex 0 0 1\nvertex 1 0 1\nvertex 0 1 1\n"
        "endloop\nendfacet\nendsolid\n";
    const auto read = read_stl(write("mixed.stl", text));
    ASSERT_EQ(read.size(), 2u);
    EXPECT_EQ(read[0].b, Vec3(1, 0, 0));
    EXPECT_EQ(read[1].c, Vec3(0, 1, 1));
}

TEST_F(StlReader, MissingFile) {
    const std::string file = path("absent.stl");
    const std::string message = error_of(file);
    EXPECT_NE(message.find(file), std::string::npos) << message;
    EXPECT_NE(message.find("cannot open"), std::string::npos) << message;
}

TEST_F(StlReader, TruncatedBinary) {
    std::string bytes = binary_stl(reference_box(), "binary header");
    bytes.resize(bytes.size() - 10);
    const std::string file = write("cut.stl", bytes);
    const std::string message = error_of(file);
    EXPECT_NE(message.find(file), std::string::npos) << message;
    EXPECT_NE(message.find("truncated"), std::string::npos) << message;
    EXPECT_NE(message.find("12 facets"), std::string::npos) << message;

    // A header starting with "solid" reads as ASCII first; the message gives both readings.
    std::string solid = binary_stl(reference_box(), "solid header");
    solid.resize(solid.size() - 10);
    const std::string solid_file = write("cut_solid.stl", solid);
    const std::string both = error_of(solid_file);
    EXPECT_NE(both.find(solid_file), std::string::npos) << both;
    EXPECT_NE(both.find("malformed ASCII"), std::string::npos) << both;
    EXPECT_NE(both.find("read as binary"), std::string::npos) << both;
}

TEST_F(StlReader, MalformedAsciiNamesTheLine) {
    std::string text = ascii_stl(reference_box());
    // Line 5 is the second vertex of the first facet.
    std::size_t at = 0;
    for (int line = 1; line < 5; ++line) at = text.find('\n', at) + 1;
    text.replace(at, text.find('\n', at) - at, "      vertex 1 2 three");
    const std::string file = write("bad.stl", text);
    const std::string message = error_of(file);
    EXPECT_NE(message.find(file + ":5:"), std::string::npos) << message;
    EXPECT_NE(message.find("'three'"), std::string::npos) << message;

    const std::string unterminated = write("open.stl", "solid x\nfacet normal 0 0 1\nouter loop\n");
    const std::string end = error_of(unterminated);
    EXPECT_NE(end.find(unterminated), std::string::npos) << end;
    EXPECT_NE(end.find("end of the file"), std::string::npos) << end;

    const std::string other = write("other.stl", "hello");
    EXPECT_NE(error_of(other).find(other), std::string::npos);
}

TEST_F(StlReader, ZeroFacets) {
    const std::string ascii = write("empty_ascii.stl", "solid empty\nendsolid empty\n");
    const std::string binary = write("empty_binary.stl", binary_stl({}, "no facets"));
    for (const std::string& file : {ascii, binary}) {
        const std::string message = error_of(file);
        EXPECT_NE(message.find(file), std::string::npos) << message;
        EXPECT_NE(message.find("zero facets"), std::string::npos) << message;
    }
}

TEST_F(StlReader, DegenerateFacetsAreListedByIndex) {
    auto facets = reference_box();
    facets[3] = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}};  // collinear
    facets[7] = {{1, 2, 3}, {1, 2, 3}, {0, 0, 0}};  // repeated corner
    for (const std::string& file : {write("flat.stl", ascii_stl(facets)),
                                    write("flat_binary.stl", binary_stl(facets, "b"))}) {
        const std::string message = error_of(file);
        EXPECT_NE(message.find(file), std::string::npos) << message;
        EXPECT_NE(message.find("2 of 12 facets are degenerate"), std::string::npos) << message;
        EXPECT_NE(message.find("facet 3"), std::string::npos) << message;
        EXPECT_NE(message.find("facet 7"), std::string::npos) << message;
    }
}

TEST_F(StlReader, RejectsANonPositiveScale) {
    const std::string file = write("box.stl", ascii_stl(reference_box()));
    for (double scale : {0.0, -1.0, std::nan("")}) {
        const std::string message = error_of(file, scale);
        EXPECT_NE(message.find(file), std::string::npos) << message;
        EXPECT_NE(message.find("scale"), std::string::npos) << message;
    }
}

}  // namespace
}  // namespace grainlab::io
