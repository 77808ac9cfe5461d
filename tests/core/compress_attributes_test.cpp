// The attribute section (core/compress): cycle rotation and decoded order, exact round trips
// of every part, the compact storage, hostile input (every truncation, random damage, each
// check's message), and whole-mesh coding with every connectivity coder keeping everything
// attached to the right vertex, face and corner.

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <functional>
#include <random>

#include "core/analysis/analysis.h"
#include "core/common/error.h"
#include "core/compress/compress.h"
#include "core/connectivity/connectivity.h"
#include "core/generate/generate.h"
#include "core/io/io.h"
#include "tests/core/attribute_fixtures.h"
#include "tests/core/connectivity_fixtures.h"
#include "tests/core/io_test_support.h"
#include "tests/core/mesh_fixtures.h"

namespace ps {
namespace {

using attribute_fixtures::bare;
using attribute_fixtures::decorate;
using Bytes = std::vector<std::uint8_t>;
using testing::error_of;

// The section read back onto the bare mesh (positions stored as float64).
IndexedMesh read_back(const Bytes& section, const IndexedMesh& like, const std::string& source = "s") {
  IndexedMesh mesh = bare(like);
  read_attributes(section, mesh, source, 0);
  return mesh;
}

// --- rotation and decoded order ---------------------------------------------------------------

TEST(CompressOrder, RotateCyclesTurnsCornersAndTheirAttributesTogether) {
  IndexedMesh mesh = fixtures::make_mesh({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 2, 3}});
  mesh.texcoords.corner_index = {10, 11, 12, 13, 14, CornerAttribute::kNoIndex};
  mesh.texcoords.values.resize(15);
  mesh.corner_normals.corner_index = {0, 1, 2, 3, 4, 5};
  mesh.corner_normals.values.resize(6);
  const std::uint32_t first[] = {1, 2};
  rotate_cycles(mesh, first);
  EXPECT_EQ(mesh.face_vertices, (std::vector<std::uint32_t>{1, 2, 0, 3, 0, 2}));
  EXPECT_EQ(mesh.texcoords.corner_index, (std::vector<std::uint32_t>{11, 12, 10, CornerAttribute::kNoIndex, 13, 14}));
  EXPECT_EQ(mesh.corner_normals.corner_index, (std::vector<std::uint32_t>{1, 2, 0, 5, 3, 4}));
}

TEST(CompressOrder, RotateCyclesRejectsFirstCornersThatDoNotFit) {
  IndexedMesh mesh = fixtures::make_mesh({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}, {{0, 1, 2}});
  mesh.add_face(std::vector<std::uint32_t>{});
  const std::uint32_t too_far[] = {3, 0};
  EXPECT_EQ(error_of([&] { rotate_cycles(mesh, too_far); }), "element 0: face of degree 3 cannot start at corner 3");
  const std::uint32_t empty_face[] = {0, 1};
  EXPECT_EQ(error_of([&] { rotate_cycles(mesh, empty_face); }), "element 1: face of degree 0 cannot start at corner 1");
  const std::uint32_t one[] = {0};
  EXPECT_EQ(error_of([&] { rotate_cycles(mesh, one); }), "a rotation needs one first corner per face: 1 for 2 faces");
}

TEST(CompressOrder, InDecodedOrderPermutesThenStartsEachCycleWhereTheDecoderDoes) {
  IndexedMesh input = fixtures::make_mesh({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 2, 3}});
  input.texcoords.dimension = 1;
  input.texcoords.values = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}, {5, 0, 0}};
  input.texcoords.corner_index = {0, 1, 2, 3, 4, 5};
  input.face_group = {0, 1};
  input.groups = {{"", "a", "", ""}, {"", "b", "", ""}};
  // Decoded: face 0 is input face 1, its input first corner at decoded corner 1; decoded face
  // 1 is input face 0, unrotated; vertices reversed.
  const DecodedOrder order{{3, 2, 1, 0}, {1, 0}, {1, 0}};
  const IndexedMesh decoded = in_decoded_order(input, order);
  // Input face 1 (0 2 3) in new numbers is (3 1 0); starting one corner earlier: (0 3 1).
  EXPECT_EQ(decoded.face_vertices, (std::vector<std::uint32_t>{0, 3, 1, 3, 2, 1}));
  EXPECT_EQ(decoded.texcoords.corner_index, (std::vector<std::uint32_t>{5, 3, 4, 0, 1, 2}));
  EXPECT_EQ(decoded.face_group, (std::vector<std::uint32_t>{1, 0}));
  EXPECT_EQ(in_decoded_order(input, DecodedOrder{}), input);
  EXPECT_EQ(error_of([&] { in_decoded_order(input, DecodedOrder{{3, 2, 1, 0}, {1, 0}, {3, 0}}); }),
            "element 0: decoded face of degree 3 cannot have rotation 3");
}

// --- the section itself ---------------------------------------------------------------------

TEST(CompressAttributes, AnAttributeFreeMeshWritesNothing) {
  const IndexedMesh mesh = coding_fixtures::cube();
  EXPECT_FALSE(has_attributes(mesh, ScalarType::float64));
  EXPECT_TRUE(write_attributes(mesh, DecodedOrder{}, ScalarType::float64).empty());
  // Only the declared position type differs: version, parts and one byte (no element counts).
  EXPECT_TRUE(has_attributes(mesh, ScalarType::float32));
  const Bytes section = write_attributes(mesh, DecodedOrder{}, ScalarType::float32);
  EXPECT_EQ(section.size(), 1u + 4 + 1);
  IndexedMesh back = bare(mesh);
  back.position_type = ScalarType::float32;
  read_attributes(section, back, "s", 0);
  EXPECT_EQ(back.position_type, ScalarType::float64);
  IndexedMesh untouched = bare(mesh);
  read_attributes({}, untouched, "s", 0);
  EXPECT_EQ(untouched, bare(mesh));
}

TEST(CompressAttributes, EveryPartComesBackExactly) {
  for (const auto& [name, shape] : coding_fixtures::manifold_fixtures()) {
    SCOPED_TRACE(name);
    const IndexedMesh mesh = decorate(shape);
    const Bytes section = write_attributes(mesh, DecodedOrder{}, ScalarType::float64);
    EXPECT_EQ(read_back(section, mesh), mesh);
  }
}

TEST(CompressAttributes, DoublesComeBackBitForBit) {
  IndexedMesh mesh = coding_fixtures::cube();
  PropertyColumn odd = attribute_fixtures::scalar_column("odd", ScalarType::float32);
  const double payload_nan = std::bit_cast<double>(0x7ff4000000000123ull);
  const double values[8] = {payload_nan, -0.0, std::numeric_limits<double>::infinity(), 1e-310, 0.1, -1, 3, 0};
  odd.values.assign(values, values + 8);
  mesh.vertex_properties = {odd};
  mesh.texcoords.dimension = 2;
  mesh.texcoords.values = {{-0.0, payload_nan, 0}, {0.5, 0.25, 7}};  // a non-zero third component
  const IndexedMesh back = read_back(write_attributes(mesh, DecodedOrder{}, ScalarType::float64), mesh);
  ASSERT_EQ(back.vertex_properties.size(), 1u);
  for (std::size_t v = 0; v < 8; ++v)
    EXPECT_EQ(std::bit_cast<std::uint64_t>(back.vertex_properties[0].values[v]), std::bit_cast<std::uint64_t>(values[v]))
        << v;
  ASSERT_EQ(back.texcoords.values.size(), 2u);
  EXPECT_TRUE(std::signbit(back.texcoords.values[0][0]));
  EXPECT_EQ(std::bit_cast<std::uint64_t>(back.texcoords.values[0][1]), 0x7ff4000000000123ull);
  EXPECT_EQ(back.texcoords.values[1][2], 7);
  EXPECT_TRUE(back.texcoords.corner_index.empty());
}

TEST(CompressAttributes, ValuesAreStoredInTheirDeclaredTypeWhenTheyFit) {
  IndexedMesh mesh;
  mesh.positions.resize(100);
  PropertyColumn red = attribute_fixtures::scalar_column("red", ScalarType::uint8);
  for (int v = 0; v < 100; ++v) red.values.push_back(v * 2);
  mesh.vertex_properties = {red};
  const std::size_t header = 1 + 4 + 16, column = 4 + (4 + 3) + 3;
  EXPECT_EQ(write_attributes(mesh, DecodedOrder{}, ScalarType::float64).size(), header + column + 100);
  mesh.vertex_properties[0].values[5] = 3.5;  // not a uchar: the column goes as double
  const Bytes section = write_attributes(mesh, DecodedOrder{}, ScalarType::float64);
  EXPECT_EQ(section.size(), header + column + 800);
  EXPECT_EQ(read_back(section, mesh), mesh);
}

// --- hostile input --------------------------------------------------------------------------

// Small but fully decorated: a bowtie and a quad with every part.
IndexedMesh small_decorated() {
  return decorate(fixtures::disjoint_union(fixtures::bowtie(), coding_fixtures::grid(1, 1)));
}

TEST(CompressAttributesHostile, EveryTruncationIsAnErrorNamingTheSourceAndByte) {
  const IndexedMesh mesh = small_decorated();
  const Bytes section = write_attributes(mesh, DecodedOrder{}, ScalarType::float64);
  ASSERT_GT(section.size(), 200u);
  for (std::size_t size = 1; size < section.size(); ++size) {
    IndexedMesh target = bare(mesh);
    const std::string message =
        error_of([&] { read_attributes(std::span(section).first(size), target, "cut.pscm", 1000); });
    ASSERT_EQ(message.substr(0, 15), "cut.pscm: byte ") << size << ": " << message;
    const std::uint64_t offset = std::stoull(message.substr(15));
    EXPECT_GE(offset, 1000u);
    EXPECT_LE(offset, 1000u + size) << message;
  }
}

TEST(CompressAttributesHostile, RandomDamageIsAnErrorOrAMeshNeverACrash) {
  const IndexedMesh mesh = small_decorated();
  const Bytes section = write_attributes(mesh, DecodedOrder{}, ScalarType::float64);
  std::mt19937 random(5);
  std::size_t errors = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    Bytes damaged = section;
    const int flips = 1 + trial % 4;
    for (int i = 0; i < flips; ++i) damaged[random() % damaged.size()] ^= std::uint8_t(1 + random() % 255);
    IndexedMesh target = bare(mesh);
    try {
      read_attributes(damaged, target, "noise", 0);
      // Whatever decodes is a consistent mesh: the writer accepts it again.
      (void)write_attributes(target, DecodedOrder{}, ScalarType::float64);
    } catch (const Error& error) {
      ++errors;
      EXPECT_EQ(std::string(error.what()).substr(0, 11), "noise: byte") << error.what();
    }
  }
  EXPECT_GT(errors, 1000u);
}

// The section with one little-endian u32 overwritten.
Bytes with_u32(Bytes bytes, std::size_t at, std::uint32_t value) {
  for (int i = 0; i < 4; ++i) bytes[at + i] = std::uint8_t(value >> (8 * i));
  return bytes;
}

TEST(CompressAttributesHostile, EachCheckSaysWhatWasExpected) {
  IndexedMesh mesh = coding_fixtures::cube();
  mesh.comments = {"hello"};
  const Bytes section = write_attributes(mesh, DecodedOrder{}, ScalarType::float64);
  ASSERT_EQ(section.size(), 5u + 4 + 4 + 5);  // no element counts: no part has per-element data
  const auto read = [&](const Bytes& bytes) {
    return error_of([&] {
      IndexedMesh target = bare(mesh);
      read_attributes(bytes, target, "a.pscm", 100);
    });
  };
  Bytes bad = section;
  bad[0] = 9;
  EXPECT_EQ(read(bad), "a.pscm: byte 100: unsupported attribute section version 9 (expected 1)");
  EXPECT_EQ(read(with_u32(section, 1, 1u << 20)), "a.pscm: byte 101: unknown attribute parts in 1048576");
  // A comment count the remaining 9 bytes cannot hold: refused before allocating.
  EXPECT_EQ(read(with_u32(section, 5, 4000000000u)),
            "a.pscm: byte 105: 4000000000 comments need at least 4 bytes each, 9 remain");
  EXPECT_EQ(read(with_u32(section, 9, 6)), "a.pscm: byte 113: truncated: expected 6 more bytes for comments, found 5");
  bad = section;
  bad.push_back(0);
  EXPECT_EQ(read(bad), "a.pscm: byte 118: 1 bytes after the attribute section's end");
}

TEST(CompressAttributesHostile, IndicesAreCheckedAgainstWhatTheyIndex) {
  IndexedMesh mesh = coding_fixtures::cube();  // 24 corners
  mesh.corner_normals.dimension = 3;
  mesh.corner_normals.values = {{0, 0, 1}, {0, 1, 0}};
  mesh.corner_normals.corner_index.assign(24, 1);
  mesh.corner_normals.corner_index[3] = CornerAttribute::kNoIndex;
  mesh.groups = {{}, {"", "g", "", ""}};
  mesh.face_group = {0, 1, 0, 1, 0, 1};
  const Bytes section = write_attributes(mesh, DecodedOrder{}, ScalarType::float64);
  // Layout: 21 header; normals: dimension, components, type, u32 count, 2 x 3 floats, flag,
  // width, 24 indices; groups: u32 count, 2 x 4 strings, flag, width, 6 indices.
  const std::size_t indices = 21 + 3 + 4 + 24 + 1 + 1;
  ASSERT_EQ(section[indices - 1], 1);  // one byte per index
  const auto read = [&](const Bytes& bytes) {
    return error_of([&] {
      IndexedMesh target = bare(mesh);
      read_attributes(bytes, target, "n", 0);
    });
  };
  EXPECT_EQ(read(with_u32(section, 5, 9)), "n: byte 5: attributes for 9 vertices, 6 faces and 24 corners; the mesh has 8, 6 and 24");
  Bytes bad = section;
  bad[indices + 5] = 2;
  EXPECT_EQ(read(bad), "n: byte " + std::to_string(indices + 5) +
                           ": the corner normals index of corner 5 is 2, expected below 2");
  const std::size_t groups = indices + 24 + 4 + 16 + 17 + 1 + 1;
  ASSERT_EQ(section.size(), groups + 6);
  bad = section;
  bad[groups + 2] = 0xFF;
  EXPECT_EQ(read(bad), "n: byte " + std::to_string(groups + 2) + ": the group of face 2 is missing");
  bad = section;
  bad[groups + 2] = 2;
  EXPECT_EQ(read(bad), "n: byte " + std::to_string(groups + 2) + ": the group of face 2 is 2, expected below 2");
  bad = section;
  bad[groups - 1] = 3;
  EXPECT_EQ(read(bad), "n: byte " + std::to_string(groups - 1) + ": index width 3 for the group of face (expected 1, 2 or 4)");
  const IndexedMesh back = read_back(section, mesh, "n");
  EXPECT_EQ(back.corner_normals, mesh.corner_normals);
  EXPECT_EQ(back.face_group, mesh.face_group);
}

TEST(CompressAttributesHostile, AMeshWhosePartsDoNotFitIsRefusedByTheWriter) {
  IndexedMesh mesh = coding_fixtures::cube();
  mesh.texcoords.dimension = 2;
  mesh.texcoords.values = {{0, 0, 0}};
  mesh.texcoords.corner_index.assign(24, 0);
  mesh.texcoords.corner_index[9] = 1;
  EXPECT_EQ(error_of([&] { write_attributes(mesh, DecodedOrder{}, ScalarType::float64); }),
            "element 9: texture coordinates: corner uses value 1 of 1");
  mesh = coding_fixtures::cube();
  mesh.face_group = {0};
  mesh.groups = {{}};
  EXPECT_EQ(error_of([&] { write_attributes(mesh, DecodedOrder{}, ScalarType::float64); }),
            "the mesh has 1 face groups for 6 faces");
  mesh = coding_fixtures::cube();
  PropertyColumn list = attribute_fixtures::list_column("l", ScalarType::uint8, ScalarType::int32);
  list.values = {1, 2};
  list.offsets = {0, 2, 1, 2, 2, 2, 2, 2, 2};
  mesh.vertex_properties = {list};
  EXPECT_EQ(error_of([&] { write_attributes(mesh, DecodedOrder{}, ScalarType::float64); }),
            "vertex property 'l' has decreasing list offsets");
}

// --- whole-mesh coding --------------------------------------------------------------------------

constexpr ConnectivityCoder kCoders[] = {ConnectivityCoder::degree, ConnectivityCoder::face_fixer,
                                         ConnectivityCoder::face_fixer_decoder_order,
                                         ConnectivityCoder::face_fixer_quad_grids, ConnectivityCoder::edgebreaker};

std::vector<std::pair<std::string, IndexedMesh>> decorated_meshes() {
  std::vector<std::pair<std::string, IndexedMesh>> all;
  all.emplace_back("mixed polygons", decorate(coding_fixtures::mixed_polygons(4, 3)));
  all.emplace_back("quad grid", decorate(coding_fixtures::grid(9, 8)));
  all.emplace_back("holed slab", decorate(coding_fixtures::holed_slab(2)));
  all.emplace_back("generated nonmanifold", decorate(coding_fixtures::generated(Shape::nonmanifold, 0)));
  all.emplace_back("fin and bowtie", decorate(fixtures::disjoint_union(fixtures::cube_with_fin(), fixtures::bowtie())));
  {
    IndexedMesh mesh = coding_fixtures::grid(3, 2);
    coding_fixtures::add(mesh, {0, 0, 1});     // degenerate
    coding_fixtures::add(mesh, {0, 1, 5, 4});  // duplicate of face 0
    coding_fixtures::add(mesh, {5, 4, 0, 1});  // the same, rotated
    mesh.positions.push_back({9, 9, 9});       // unreferenced
    all.emplace_back("set-aside faces", decorate(mesh));
  }
  for (const char* file : {"decorated.obj", "decorated.ply"})
    all.emplace_back(file, load_mesh(std::string(POLYSTREAM_TEST_DATA) + "/compress/" + file).mesh);
  return all;
}

// Lossless geometry, so that positions compare bit for bit.
ConnectivityOptions lossless() {
  ConnectivityOptions options;
  options.geometry.lossless = true;
  return options;
}

IndexedMesh code_and_decode(const IndexedMesh& mesh, ConnectivityCoder coder, bool keep_order) {
  ConnectivityOptions options = lossless();
  options.coder = coder;
  options.keep_order = keep_order;
  const CodedMesh coded = encode_mesh(mesh, options);
  const CodedMesh reread = read_coded_mesh(write_coded_mesh(coded), "m.pscm");
  EXPECT_EQ(reread, coded);
  return decode_mesh(reread, "m.pscm");
}

TEST(CompressCoding, EveryCoderReturnsEveryAttributeOnTheRightElementAndCorner) {
  CompareOptions up_to_order;
  up_to_order.mode = CompareMode::up_to_order;
  for (const auto& [name, mesh] : decorated_meshes()) {
    for (const ConnectivityCoder coder : kCoders) {
      SCOPED_TRACE(name + ", " + std::string(connectivity_coder_name(coder)));
      const IndexedMesh decoded = code_and_decode(mesh, coder, false);
      const MeshComparison same = compare_meshes(mesh, decoded, up_to_order);
      EXPECT_TRUE(same.equal) << same.first_difference;
      // What compare leaves out, and the tables that do not move.
      EXPECT_EQ(decoded.comments, mesh.comments);
      EXPECT_EQ(decoded.position_type, mesh.position_type);
      EXPECT_EQ(decoded.groups, mesh.groups);
      EXPECT_EQ(decoded.texcoords.values, mesh.texcoords.values);
      EXPECT_EQ(decoded.corner_normals.values, mesh.corner_normals.values);
      EXPECT_EQ(decoded.extra_elements, mesh.extra_elements);
      EXPECT_EQ(decoded.material_libraries, mesh.material_libraries);
      // The same mesh in decoded order, element for element.
      const IndexedMesh stripped = bare(decoded);
      EXPECT_FALSE(compare_meshes(mesh, stripped, up_to_order).equal);
    }
  }
}

TEST(CompressCoding, KeepOrderReturnsTheInputMeshExactly) {
  for (const auto& [name, mesh] : decorated_meshes()) {
    for (const ConnectivityCoder coder : kCoders) {
      SCOPED_TRACE(name + ", " + std::string(connectivity_coder_name(coder)));
      EXPECT_TRUE(code_and_decode(mesh, coder, true) == mesh);
    }
  }
}

TEST(CompressCoding, TheSectionFollowsTheDecodedOrderExactly) {
  // Decoding without keep_order gives the input in decoded order: the decoded mesh's own
  // section equals the one the encoder wrote.
  const IndexedMesh mesh = decorate(coding_fixtures::mixed_polygons(5, 4));
  for (const ConnectivityCoder coder : kCoders) {
    SCOPED_TRACE(connectivity_coder_name(coder));
    ConnectivityOptions options = lossless();
    options.coder = coder;
    const CodedMesh coded = encode_mesh(mesh, options);
    const IndexedMesh decoded = decode_mesh(coded);
    EXPECT_EQ(write_attributes(decoded, DecodedOrder{}, coded.position_type), coded.attributes);
  }
}

TEST(CompressCoding, DamagedAttributesInAFileNameTheFileOffset) {
  IndexedMesh mesh = coding_fixtures::cube();
  mesh.comments = {"x"};
  CodedMesh coded = encode_mesh(mesh);
  ASSERT_FALSE(coded.attributes.empty());
  coded.attributes[0] = 5;
  const std::uint64_t at = coded_mesh_attributes_offset(coded);
  EXPECT_EQ(error_of([&] { decode_mesh(coded, "f.pscm"); }),
            "f.pscm: byte " + std::to_string(at) + ": unsupported attribute section version 5 (expected 1)");
  const Bytes file = write_coded_mesh(coded);
  EXPECT_EQ(file[at], 5);
}

// --- the container ----------------------------------------------------------------------------

TEST(CompressContainer, AnAttributeFreeMeshCostsItsBlockSizeAndChecksum) {
  IndexedMesh mesh = coding_fixtures::cube();
  // Declared float64, stored losslessly as float32: the declared type is kept (6 bytes).
  EXPECT_EQ(encode_mesh(mesh, lossless()).attributes.size(), 6u);
  EXPECT_TRUE(encode_mesh(mesh).attributes.empty());  // quantized positions decode as float64
  mesh.position_type = ScalarType::float32;
  const CodedMesh coded = encode_mesh(mesh, lossless());
  EXPECT_TRUE(coded.attributes.empty());
  const Bytes file = write_coded_mesh(coded);
  // 48 header bytes + header CRC, and each block with its CRC; version 2 was 40 + blocks.
  const std::size_t geometry = write_geometry_section(coded.geometry).size();
  EXPECT_EQ(file.size(), 52 + coded.connectivity.size() + 4 + geometry + 4 + 0 + 4);
}

TEST(CompressContainer, EveryBlockIsChecked) {
  IndexedMesh mesh = coding_fixtures::cube();
  mesh.comments = {"checked"};
  const CodedMesh coded = encode_mesh(mesh, lossless());
  const Bytes file = write_coded_mesh(coded);
  const std::size_t connectivity = 52, geometry = connectivity + coded.connectivity.size() + 4;
  ASSERT_EQ(coded_mesh_geometry_offset(coded), geometry);
  const std::size_t attributes = coded_mesh_attributes_offset(coded);
  ASSERT_EQ(attributes, geometry + write_geometry_section(coded.geometry).size() + 4);
  struct Case {
    std::size_t at;
    std::string what;
  };
  for (const Case& c : {Case{20, "the header"}, Case{connectivity, "the connectivity"}, Case{attributes - 5, "the geometry"},
                        Case{attributes + 3, "the attributes"}}) {
    Bytes bad = file;
    bad[c.at] ^= 0x10;
    const std::string message = error_of([&] { read_coded_mesh(bad, "c.pscm"); });
    EXPECT_NE(message.find("damaged: the CRC-32 of " + c.what + " is 0x"), std::string::npos) << message;
  }
}

TEST(CompressContainer, Version2FilesStillDecode) {
  IndexedMesh mesh = coding_fixtures::mixed_polygons(3, 3);
  mesh.position_type = ScalarType::float32;  // nothing for the attribute block
  const CodedMesh coded = encode_mesh(mesh, lossless());
  ASSERT_TRUE(coded.attributes.empty());
  // Version 2: the 40-byte header (no attribute size, no CRC-32s), then the two blocks.
  Bytes file = write_coded_mesh(coded);
  Bytes old(file.begin(), file.begin() + 40);
  old[4] = 2;
  old.insert(old.end(), coded.connectivity.begin(), coded.connectivity.end());
  const Bytes geometry = write_geometry_section(coded.geometry);
  old.insert(old.end(), geometry.begin(), geometry.end());
  const CodedMesh reread = read_coded_mesh(old, "v2.pscm");
  EXPECT_EQ(reread, coded);
  EXPECT_TRUE(compare_meshes(mesh, decode_mesh(reread), {CompareMode::up_to_order, std::nullopt}).equal);
}

// --- golden file: attribute section version 1 frozen ------------------------------------------

TEST(CompressGolden, ADecoratedMeshFileDecodesAndReencodesByteForByte) {
  const IndexedMesh mesh = decorate(coding_fixtures::mixed_polygons(3, 2));
  const std::string path = std::string(POLYSTREAM_TEST_DATA) + "/compress/golden_decorated.pscm";
  // Frozen with connectivity revision 0 (the file predates revision 1): this test is about the
  // attribute section, the connectivity goldens freeze each revision.
  ConnectivityOptions options = lossless();
  options.revision = 0;
  const Bytes encoded = write_coded_mesh(encode_mesh(mesh, options));
  if (std::getenv("POLYSTREAM_REGENERATE_GOLDEN"))
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(encoded.data()), std::streamsize(encoded.size()));
  std::ifstream in(path, std::ios::binary);
  const Bytes golden{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  ASSERT_FALSE(golden.empty()) << "missing golden file (POLYSTREAM_REGENERATE_GOLDEN=1 writes it)";
  EXPECT_EQ(encoded, golden) << "the bytes changed: bump the version or keep decoding the old one";
  const MeshComparison same =
      compare_meshes(mesh, decode_mesh(read_coded_mesh(golden, path), path), {CompareMode::up_to_order, std::nullopt});
  EXPECT_TRUE(same.equal) << same.first_difference;
}

}  // namespace
}  // namespace ps
