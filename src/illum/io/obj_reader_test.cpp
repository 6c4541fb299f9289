// SPDX-License-Identifier: Apache-2.0
// OBJ and MTL files written by hand: every mapped key, the triangulation and index forms, and
// each failure the reader must report with its position.

#include "illum/io/obj_reader.h"

#include <atomic>
#include <charconv>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include <fmt/format.h>

#include "illum/io/load_limits.h"
#include "illum/io/model_reader.h"
#include "illum/io/obj_tokenizer.h"
#include "illum/output/image_io.h"

namespace illum {
namespace {

namespace fs = std::filesystem;

// A fresh folder per test, removed afterwards.
class ObjFiles : public ::testing::Test {
  protected:
    void SetUp() override {
        folder = fs::temp_directory_path() /
                 ("illum-obj-" +
                  std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        fs::remove_all(folder);
        fs::create_directories(folder);
    }
    void TearDown() override { fs::remove_all(folder); }
    std::string write(const std::string& name, const std::string& text) const {
        const fs::path p = folder / name;
        std::ofstream(p, std::ios::binary) << text;
        return p.string();
    }
    // A 2×2 texture: red, green / blue, white (top row first), sRGB-encoded bytes.
    std::string writeTexture(const std::string& name) const {
        const fs::path p = folder / name;
        const std::vector<std::uint8_t> rgb = {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255};
        writePng8(rgb, 2, 2, p.string(), true);
        return p.string();
    }
    fs::path folder;
};

std::string errorOf(const std::string& text) {
    try {
        readObjString(text, "m.obj");
    } catch (const Error& e) {
        return e.what();
    }
    return "no error";
}

// The OBJ reader's whole numbers (face indices) are std::from_chars's: every count of digits
// from 1 to 21, with and without '-', before each kind of byte that ends them (a byte over
// 0xF9 among them, whose + 6 carries out of it in the reader's 8-byte test) or the buffer's
// end, with fewer and more than 8 bytes left; and no number where no digit starts.
TEST(ObjTokenizer, WholeNumbersAreFromCharsForEveryLength) {
    const std::string digits = "9081726354453627180918273645";
    for (int n = 1; n <= 21; ++n) {
        for (const char* sign : {"", "-"}) {
            for (const std::string& after :
                 {std::string("/"), std::string(" 12"), std::string("\n"), std::string("x"),
                  std::string("\xff\xfa"
                              "9"),
                  std::string("/2/3 4/5/6"), std::string()}) {
                const std::string number = sign + digits.substr(0, static_cast<std::size_t>(n));
                const std::string text = number + after;
                const char* end = text.data() + text.size();
                std::int64_t expected = 0;
                const auto [next, ec] = std::from_chars(text.data(), end, expected);
                const char* p = text.data();
                std::int64_t got = -1;
                const bool ok = obj::readInteger(p, end, got);
                const std::string where = text + " (" + std::to_string(n) + " digits)";
                EXPECT_EQ(ok, ec == std::errc()) << where;
                if (!ok || ec != std::errc()) continue;
                EXPECT_EQ(got, expected) << where;
                EXPECT_EQ(p, next) << where;
            }
        }
    }
    for (const std::string text : {"", "-", "/1", "-/", " 1", "--1", "x123456789"}) {
        const char* p = text.data();
        std::int64_t got = 0;
        EXPECT_FALSE(obj::readInteger(p, text.data() + text.size(), got)) << text;
        EXPECT_EQ(p, text.data()) << text;
    }
}

TEST_F(ObjFiles, ReadsVerticesNormalsTexcoordsAndTriangulatesPolygons) {
    const ObjModel m = readObjString(
        "# a quad and a triangle\r\n"
        "v 0 0 0\r\nv 1 0 0\r\nv 1 1 0\r\nv 0 1 0\r\n"
        "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
        "vn 0 0 2\n"  // not unit: normalised
        "f 1/1/1 2/2/1 3/3/1 4/4/1\n"
        "f -4/-4/-1 -3/-3/-1 -2/-2/-1\n",  // negative: relative to the newest
        "m.obj");
    EXPECT_EQ(m.mesh.triangleCount(), 3u);
    // (v, vt, vn) triples: 4 distinct corners.
    EXPECT_EQ(m.mesh.vertexCount(), 4u);
    ASSERT_EQ(m.mesh.normals.size(), 12u);
    EXPECT_FLOAT_EQ(m.mesh.normals[2], 1.0f);
    ASSERT_EQ(m.mesh.uvs.size(), 8u);
    // The fan of the quad: (1, 2, 3), (1, 3, 4); the last face is (1, 2, 3) again.
    const std::vector<std::uint32_t> expected = {0, 1, 2, 0, 2, 3, 0, 1, 2};
    EXPECT_EQ(m.mesh.indices, expected);
    EXPECT_TRUE(m.warnings.empty());
}

TEST_F(ObjFiles, SharedIndicesKeepTheFileVertices) {
    const ObjModel m = readObjString(
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvn 0 0 1\nvn 0 0 1\nf 1//1 2//2 3//3\n", "m.obj");
    EXPECT_EQ(m.mesh.vertexCount(), 3u);
    EXPECT_EQ(m.mesh.normals.size(), 9u);
}

TEST_F(ObjFiles, WithoutNormalsTheMeshIsLeftForTheCreaseAngle) {
    const ObjModel m = readObjString("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "m.obj");
    EXPECT_TRUE(m.mesh.normals.empty());
    EXPECT_TRUE(m.mesh.uvs.empty());
}

TEST_F(ObjFiles, MalformedFilesNameLineAndColumn) {
    EXPECT_EQ(errorOf("v 0 0 0\nv 1 0 0\nf 1 2\n"),
              "m.obj:3:1: error: a face needs at least 3 corners (got 2)");
    EXPECT_EQ(errorOf("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n"),
              "m.obj:4:7: error: vertex index 7 out of range (the file has 3 vertices)");
    EXPECT_EQ(errorOf("v 0 0 0\nf 0 1 1\n"),
              "m.obj:2:3: error: OBJ indices start at 1; 0 is invalid");
    EXPECT_EQ(errorOf("v 0 zero 0\n"), "m.obj:1:5: error: expected a number");
    EXPECT_EQ(errorOf("v 0 nan 0\n"), "m.obj:1:5: error: the number must be finite");
    EXPECT_EQ(errorOf("v 1 2 3 4 5 6 7 8\n"),
              "m.obj:1:17: error: unexpected text after the numbers");
    // Texture coordinates and normals too; of several, the first in the file (its corner's
    // column), in a chunk of its own or not.
    EXPECT_EQ(errorOf("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/2\n"),
              "m.obj:5:11: error: texture coordinate index 2 out of range (the file has 1 "
              "texture coordinate)");
    EXPECT_EQ(errorOf("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvn 0 0 1\n"
                      "f 1//1 2//1 3//1\nf 1//3 2//9 3//1\nf 9//1 2//1 3//1\n"),
              "m.obj:7:3: error: normal index 3 out of range (the file has 2 normals)");
    EXPECT_EQ(errorOf("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 4/1\nf 1/5 2/1 3/1\n"),
              "m.obj:5:11: error: vertex index 4 out of range (the file has 3 vertices)");
    EXPECT_EQ(errorOf("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 5/7 3/1\n"),
              "m.obj:5:7: error: vertex index 5 out of range (the file has 3 vertices)");
    EXPECT_EQ(errorOf("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/x 2 3\n"),
              "m.obj:4:5: error: expected a texture coordinate index");
    EXPECT_EQ(errorOf("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1x 2 3\n"),
              "m.obj:4:6: error: malformed face corner (expected v, v/vt, v//vn or v/vt/vn)");
    EXPECT_EQ(errorOf("v 0 0 0\nf -2 -1 -1\n"),
              "m.obj:2:3: error: relative vertex index points before the first vertex");
    EXPECT_EQ(errorOf("v 0 0 0\nf 99999999999 1 1\n"),
              "m.obj:2:3: error: index out of range (illum reads up to 2,147,483,647 of each)");
    EXPECT_EQ(errorOf("v 0 0 0\n"), "m.obj: error: the OBJ has no faces, points or lines");
    EXPECT_EQ(errorOf("\x01\x02garbage\xff\n"),
              "m.obj: error: the OBJ has no faces, points or lines");
}

TEST_F(ObjFiles, UnsupportedStatementsAndDegenerateFacesAreCountedWarnings) {
    const ObjModel m = readObjString(
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 1 2\ncurv 0 1 1 2\ncurv 0 1 1 2\n", "m.obj");
    EXPECT_EQ(m.mesh.triangleCount(), 1u);
    ASSERT_EQ(m.warnings.size(), 2u);
    EXPECT_EQ(toString(m.warnings[0]),
              "m.obj: warning: 1 degenerate triangles (zero area) skipped");
    EXPECT_EQ(toString(m.warnings[1]),
              "m.obj:6: warning: 'curv' is not supported by illum; 2 such lines ignored");
}

TEST_F(ObjFiles, PointsAndPolylinesAreKept) {
    // p: each index a point; l: a polyline of k vertices is k − 1 segments (v/vt allowed, vt
    // unused); negative indices count back; usemtl groups them as it does faces.
    const ObjModel m = readObjString(
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvt 0 0\n"
        "p 1 -1\nusemtl red\nl 1/1 2 3\nusemtl blue\np 2\nl -1 -2\n",
        "m.obj");
    EXPECT_EQ(m.mesh.triangleCount(), 0u);
    EXPECT_EQ(m.mesh.points, (std::vector<std::uint32_t>{0, 3, 1}));
    EXPECT_EQ(m.mesh.segments, (std::vector<std::uint32_t>{0, 1, 1, 2, 3, 2}));
    ASSERT_EQ(m.mesh.groups, (std::vector<std::string>{"", "red", "blue"}));
    EXPECT_EQ(m.mesh.pointGroup, (std::vector<std::uint32_t>{0, 0, 2}));
    EXPECT_EQ(m.mesh.segmentGroup, (std::vector<std::uint32_t>{1, 1, 2}));
    EXPECT_TRUE(m.warnings.empty());
}

TEST_F(ObjFiles, PointsBesideFacesWithTheirOwnCornersGetVerticesOfTheirOwn) {
    // The face's corners pair v with different vn: vertices per distinct corner; the point's
    // vertex 4 is added as a vertex of its own, at its position.
    const ObjModel m = readObjString(
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 5 6 7\nvn 0 0 1\nf 1//1 2//1 3//1\np 4\n", "m.obj");
    EXPECT_EQ(m.mesh.triangleCount(), 1u);
    ASSERT_EQ(m.mesh.points.size(), 1u);
    const std::size_t v = m.mesh.points[0];
    EXPECT_EQ(m.mesh.positions[3 * v], 5.0f);
    EXPECT_EQ(m.mesh.positions[3 * v + 2], 7.0f);
    EXPECT_EQ(m.mesh.normals.size(), m.mesh.positions.size());
}

TEST_F(ObjFiles, MalformedPointsAndLinesNameLineAndColumn) {
    EXPECT_EQ(errorOf("v 0 0 0\nl 1\n"),
              "m.obj:2:1: error: a line needs at least 2 vertices (got 1)");
    EXPECT_EQ(errorOf("v 0 0 0\np\n"), "m.obj:2:1: error: a point needs a vertex index");
    EXPECT_EQ(errorOf("v 0 0 0\np 1 3\n"),
              "m.obj:2:5: error: vertex index 3 out of range (the file has 1 vertex)");
    EXPECT_EQ(errorOf("v 0 0 0\nl 1 -2\n"),
              "m.obj:2:5: error: relative vertex index points before the first vertex");
    EXPECT_EQ(errorOf("v 0 0 0\np 0\n"), "m.obj:2:3: error: OBJ indices start at 1; 0 is invalid");
    EXPECT_EQ(errorOf("v 0 0 0\nl 1 1x\n"),
              "m.obj:2:6: error: malformed line vertex (expected v or v/vt)");
}

TEST_F(ObjFiles, MtlKeysMapOntoTheLecturesModel) {
    writeTexture("checker.png");
    write("m.mtl",
          "newmtl plastic\n"
          "Ka 0.1 0.2 0.3\nKd 0.5 0.4 0.2\nKs 0.3 0.3 0.3\nNs 64\nillum 2\n"
          "map_Kd -s 2 2 1 -o 0.5 0 0 checker.png\nmap_Ka checker.png\nmap_Ks checker.png\n"
          "map_d checker.png\n"
          "newmtl mirror\nKd 0 0 0\nKs 0.9 0.8 0.7\nillum 3\n"
          "newmtl glass\nKd 0.1 0.1 0.1\nKs 0.2 0.2 0.2\nNi 1.5\nd 0.1\nTf 1 0.9 0.8\nillum 7\n"
          "newmtl window\nKd 0.2 0.2 0.2\nTr 0.75\nillum 4\n"
          "newmtl lamp\nKd 1 1 1\nKe 2 1.5 1\nillum 1\n"
          "newmtl flat\nKd 0.2 0.4 0.6\nillum 0\n"
          "newmtl veil\nKd 0.5 0.5 0.5\nd 0.25\nillum 2\n"
          "newmtl fresnel\nKs 0.5 0.5 0.5\nNi 1.33\nillum 5\n");
    const std::string obj = write("m.obj",
                                  "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl plastic\nf 1 2 "
                                  "3\nusemtl glass\nf 1 2 3\n");
    const ObjModel m = readObjFile(obj);
    ASSERT_EQ(m.materials.size(), 8u);
    EXPECT_EQ(m.mesh.groups, (std::vector<std::string>{"plastic", "glass"}));
    EXPECT_EQ(m.mesh.faceGroup, (std::vector<std::uint32_t>{0, 1}));

    const Material& plastic = m.materials[0].material;
    // Kd = kd·Od, Ks = ks·Os (kd = ks = 1, the colour in Od, Os); ka·Od = Ka.
    EXPECT_EQ(plastic.diffuse, Rgb(1.0));
    EXPECT_EQ(plastic.diffuseColor, Rgb(0.5, 0.4, 0.2));
    EXPECT_EQ(plastic.specular * plastic.specularColor, Rgb(0.3, 0.3, 0.3));
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(plastic.ambient[c] * plastic.diffuseColor[c], Rgb(0.1, 0.2, 0.3)[c], 1e-6);
    EXPECT_EQ(plastic.shininess, Rgb(64.0));
    EXPECT_EQ(plastic.reflection, Rgb(0.0));
    const MaterialMaps& maps = m.materials[0].maps;
    ASSERT_TRUE(maps.diffuse && maps.ambient && maps.specular && maps.opacity);
    EXPECT_EQ(maps.diffuse.scale[0], 2.0f);
    EXPECT_EQ(maps.diffuse.offset[0], 0.5f);

    const Material& mirror = m.materials[1].material;
    EXPECT_EQ(mirror.reflection, Rgb(0.9, 0.8, 0.7));  // illum 3: kr = Ks
    EXPECT_EQ(mirror.transmission, Rgb(0.0));

    const Material& glass = m.materials[2].material;  // illum 7: refraction + Fresnel
    EXPECT_NEAR(glass.transmission.r, 0.9, 1e-6);     // kt = 1 − d
    EXPECT_EQ(glass.transmissionColor, Rgb(1.0, 0.9, 0.8));
    EXPECT_NEAR(glass.ior, 1.5, 1e-6);
    EXPECT_EQ(glass.fresnel, FresnelMode::schlick);
    EXPECT_EQ(glass.reflection, Rgb(0.2, 0.2, 0.2));

    const Material& window = m.materials[3].material;  // illum 4: glass without bending
    EXPECT_NEAR(window.transmission.r, 0.75, 1e-6);    // Tr = 1 − d
    EXPECT_EQ(window.ior, 1.0);

    const Material& lamp = m.materials[4].material;  // Ke, and illum 1: no highlight
    EXPECT_EQ(lamp.emission, Rgb(2.0, 1.5, 1.0));
    EXPECT_EQ(lamp.specular, Rgb(0.0));

    const Material& flat = m.materials[5].material;  // illum 0: the colour, unlit
    EXPECT_EQ(flat.emission, Rgb(0.2, 0.4, 0.6));
    EXPECT_EQ(flat.diffuse, Rgb(0.0));
    EXPECT_EQ(flat.ambient, Rgb(0.0));

    EXPECT_NEAR(m.materials[6].material.opacity, 0.25, 1e-6);          // d outside glass: dissolve
    EXPECT_EQ(m.materials[7].material.fresnel, FresnelMode::schlick);  // illum 5
    EXPECT_EQ(m.materials[7].material.reflection, Rgb(0.5, 0.5, 0.5));
    EXPECT_TRUE(m.warnings.empty()) << toString(m.warnings.front());
}

TEST_F(ObjFiles, UnsupportedMtlPartsAreWarningsWithTheirLines) {
    write("m.mtl",
          "newmtl a\nKd 1 1 1\nbump bumps.png\nillum 8\n"
          "newmtl b\nillum 6\n"
          "newmtl c\nmap_Kd missing.png\nillum 12\n");
    const std::string obj = write("m.obj",
                                  "mtllib m.mtl\nmtllib nowhere.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                  "usemtl a\nf 1 2 3\n");
    const ObjModel m = readObjFile(obj);
    std::vector<std::string> lines;
    for (const Warning& w : m.warnings) lines.push_back(toString(w));
    const std::string mtl = (folder / "m.mtl").string();
    const std::vector<std::string> expected = {
        mtl + ":3: warning: 'bump' is not supported by illum; ignored",
        mtl +
            ":4: warning: illum 8 (reflection without ray tracing) is approximated by illum 3 "
            "(ray-traced reflection)",
        mtl +
            ":6: warning: illum 6 asks for transparency but d is 1 (or Tr 0): the material is "
            "opaque",
        mtl + ":8: warning: map_Kd '" + (folder / "missing.png").string() +
            "' cannot be read (cannot read the texture: can't fopen); ignored",
        mtl + ":9: warning: illum 12 is not a valid illumination model (0-10); shaded as illum 2",
        obj + ":2: warning: cannot open the material library '" +
            (folder / "nowhere.mtl").string() + "'; its materials get the default material",
    };
    EXPECT_EQ(lines, expected);
}

TEST_F(ObjFiles, TexturesAreSampledBilinearlyAndWrap) {
    const auto texture = loadTexture(writeTexture("t.png"));
    ASSERT_EQ(texture->width, 2);
    TextureMap map;
    map.texture = texture;
    // Texel centres: (0.25, 0.75) is the top-left texel (v up), red.
    EXPECT_NEAR(map.sample(0.25f, 0.75f).r, 1.0f, 1e-6);
    EXPECT_NEAR(map.sample(0.25f, 0.75f).g, 0.0f, 1e-6);
    EXPECT_NEAR(map.sample(0.75f, 0.25f).b, 1.0f, 1e-6);  // bottom-right: white
    EXPECT_NEAR(map.sample(0.75f, 0.25f).r, 1.0f, 1e-6);
    // Half-way between red and green: each 0.5 in linear intensity.
    const glm::vec4 mid = map.sample(0.5f, 0.75f);
    EXPECT_NEAR(mid.r, 0.5f, 1e-6);
    EXPECT_NEAR(mid.g, 0.5f, 1e-6);
    // Wrapping: u + 1 samples the same place.
    EXPECT_EQ(map.sample(1.25f, 0.75f), map.sample(0.25f, 0.75f));
    EXPECT_EQ(map.sample(-0.75f, -0.25f), map.sample(0.25f, 0.75f));
    // sRGB 188/255 decodes to about 0.5 linear: a mid-grey byte is not half the light.
    EXPECT_NEAR(map.sampleScalar(0.25f, 0.75f), 1.0f, 1e-6);  // no alpha: the red channel
}

// --- Encodings and load limits -------------------------------------------------------------

// `text` (ASCII or UTF-8 without surrogates) as UTF-16 with its byte-order mark.
std::string utf16Of(const std::string& text, bool bigEndian) {
    std::string out = bigEndian ? std::string("\xFE\xFF", 2) : std::string("\xFF\xFE", 2);
    for (const char c : text) {
        const char units[2] = {bigEndian ? '\0' : c, bigEndian ? c : '\0'};
        out.append(units, 2);
    }
    return out;
}

const char* const kEncodedObj = "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl red\nf 1 2 3\n";
const char* const kEncodedMtl = "newmtl red\nKd 0.8 0.1 0.1\n";

std::string encodingErrorOf(const std::string& path) {
    try {
        readObjFile(path);
    } catch (const Error& e) {
        return e.what();
    }
    return "no error";
}

TEST_F(ObjFiles, ReadsUtf8WithAMarkAndUtf16LittleAndBigEndian) {
    write("m.mtl", kEncodedMtl);
    const ObjModel plain = readObjFile(write("plain.obj", kEncodedObj));
    const ObjModel marked =
        readObjFile(write("marked.obj", std::string("\xEF\xBB\xBF") + kEncodedObj));
    for (const bool big : {false, true}) {
        // Its MTL in UTF-16 as well, as a tool that writes one writes both.
        const std::string folderName = big ? "be" : "le";
        fs::create_directories(folder / folderName);
        write(folderName + "/m.mtl", utf16Of(kEncodedMtl, big));
        const ObjModel wide = readObjFile(write(folderName + "/m.obj", utf16Of(kEncodedObj, big)));
        EXPECT_EQ(wide.mesh.positions, plain.mesh.positions) << folderName;
        EXPECT_EQ(wide.mesh.indices, plain.mesh.indices) << folderName;
        ASSERT_EQ(wide.materials.size(), 1u) << folderName;
        EXPECT_EQ(wide.materials[0].name, "red");
        EXPECT_EQ(wide.materials[0].material.diffuseColor,
                  plain.materials[0].material.diffuseColor);
        EXPECT_NEAR(wide.materials[0].material.diffuseColor[0], 0.8, 1e-6);
    }
    EXPECT_EQ(marked.mesh.positions, plain.mesh.positions);
    EXPECT_EQ(marked.mesh.indices, plain.mesh.indices);
    EXPECT_EQ(marked.materials.size(), 1u);
}

TEST_F(ObjFiles, ReportsErrorsInUtf16AtTheirLineAndColumn) {
    // Positions count characters, as the user's editor shows them.
    const std::string path =
        write("bad.obj", utf16Of("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n", false));
    EXPECT_EQ(encodingErrorOf(path), path + ":4:7: error: expected a vertex index");
    std::string odd = utf16Of("v 0 0 0\n", false);
    odd.push_back('v');
    const std::string oddPath = write("odd.obj", odd);
    EXPECT_EQ(encodingErrorOf(oddPath),
              oddPath + ":2:1: error: invalid UTF-16: an odd number of bytes");
    std::string lone = utf16Of("v 0 0 0\n", true);
    lone += std::string("\xDC\x00", 2);
    const std::string lonePath = write("lone.obj", lone);
    EXPECT_EQ(encodingErrorOf(lonePath),
              lonePath + ":2:1: error: invalid UTF-16: a low surrogate without its pair");
    const std::string noMark = write("nomark.obj", utf16Of(kEncodedObj, false).substr(2));
    EXPECT_EQ(encodingErrorOf(noMark),
              noMark +
                  ":1:1: error: the text looks like UTF-16 without a byte-order mark; save it as "
                  "UTF-8, or as UTF-16 with its mark");
}

TEST_F(ObjFiles, RefusesAFileTooLargeForTheMemoryLimitBeforeReadingIt) {
    std::string text;
    for (int i = 0; i < 1000; ++i) text += "v 0.000000 1.000000 2.000000\n";
    text += "v 1 0 0\nv 0 1 0\nf 1 1001 1002\n";
    const std::string path = write("big.obj", text);
    const std::uint64_t size = fs::file_size(path);
    EXPECT_EQ(objMemoryEstimate(size), size * 5 / 2);
    {
        LoadLimits limits;
        limits.maxBytes = objMemoryEstimate(size) - 1;
        limits.maxBytesSource = "--max-memory allows";
        const ScopedLoadLimits scoped(limits);
        EXPECT_EQ(encodingErrorOf(path),
                  fmt::format("{}: error: the file is 0.0 MiB; reading it needs about 0.1 MiB, "
                              "more than the 0.1 MiB --max-memory allows",
                              path));
    }
    {
        LoadLimits limits;
        limits.maxBytes = objMemoryEstimate(size);
        const ScopedLoadLimits scoped(limits);
        EXPECT_EQ(readObjFile(path).mesh.triangleCount(), 1u);
    }
    EXPECT_EQ(readObjFile(path).mesh.triangleCount(), 1u);  // no limits outside the scope
}

TEST_F(ObjFiles, StopsReadingWhenTheCancelFlagIsRaised) {
    const std::string path = write("m.obj", kEncodedObj);
    std::atomic<bool> cancel{true};
    LoadLimits limits;
    limits.cancel = &cancel;
    const ScopedLoadLimits scoped(limits);
    EXPECT_THROW(readObjFile(path), LoadInterrupted);
    cancel = false;
    EXPECT_EQ(readObjFile(path).mesh.triangleCount(), 1u);
}

// FileAccess (load_limits.h, illum serve's requests): only files under the folder, and those
// recorded as the scene's own; the MTL libraries and textures an OBJ names too.
TEST_F(ObjFiles, FileAccessOpensOnlyFilesUnderTheFolderAndTheRecordedOnes) {
    fs::create_directories(folder / "in");
    fs::create_directories(folder / "out");
    const std::string own = write("out/own.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    write("out/far.mtl", "newmtl far\nKd 1 0 0\n");
    write("out/far.png", "not read");
    const std::string inside = write("in/m.obj",
                                     "mtllib ../out/far.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                     "usemtl far\nf 1 2 3\n");
    const FileAccess access = FileAccess::underAndOpenedBy((folder / "in").string(), [&] {
        (void)loadModelCached(own);  // the scene's own file, outside the folder
    });
    EXPECT_EQ(access.allowed.count(fs::canonical(own).string()), 1u);
    LoadLimits limits;
    limits.files = &access;
    const ScopedLoadLimits scope(limits);
    EXPECT_NO_THROW(checkFileAccess(loadLimits(), own));
    EXPECT_NO_THROW(checkFileAccess(loadLimits(), inside));
    const std::string refusal = "the viewer opens only files under the scene's folder, " +
                                fs::canonical(folder / "in").string();
    for (const std::string& outside : {(folder / "out" / "far.png").string(),
                                       (folder / "in" / ".." / "out" / "far.mtl").string()}) {
        try {
            checkFileAccess(loadLimits(), outside);
            ADD_FAILURE() << outside << " was allowed";
        } catch (const Error& e) {
            EXPECT_EQ(e.message(), refusal);
        }
    }
    EXPECT_THROW((void)loadTexture((folder / "out" / "far.png").string()), Error);
    // The OBJ under the folder reads, but not its MTL library outside it: a warning.
    const ObjModel m = readObjFile(inside);
    ASSERT_EQ(m.warnings.size(), 1u);
    EXPECT_NE(
        m.warnings[0].message.find("the material library '" +
                                   (folder / "in" / "../out/far.mtl").lexically_normal().string() +
                                   "' is not read (" + refusal + ")"),
        std::string::npos)
        << m.warnings[0].message;
}

}  // namespace
}  // namespace illum
