// Conversion between indexed meshes and streams: the interleaving worked out by hand, the
// as-stored stream, the two-pass event version, exact round trips indexed -> SMA -> SMB ->
// indexed, files on disk, and the validator and tee filters.

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "core/stream/stream.h"
#include "tests/core/stream_test_util.h"

namespace ps {
namespace {

using test::error_of;
using test::RecordingSink;
using Events = std::vector<std::string>;

// Six vertices p_i = (i, 10 + i, 20 + i); vertex 5 is unreferenced.
//   F0 = (3, 1, 4), F1 = (4, 1, 0), F2 = (0, 2, 4, 1), a quad.
// Last uses: 3 -> F0; 0, 1, 2, 4 -> F2.
IndexedMesh small_mesh() {
  IndexedMesh mesh;
  for (int i = 0; i < 6; ++i) mesh.positions.push_back({double(i), 10.0 + i, 20.0 + i});
  mesh.position_type = ScalarType::float32;
  const IndexedMesh::Index f0[] = {3, 1, 4}, f1[] = {4, 1, 0}, f2[] = {0, 2, 4, 1};
  mesh.add_face(f0);
  mesh.add_face(f1);
  mesh.add_face(f2);
  mesh.comments = {"small"};
  return mesh;
}

TEST(StreamInterleave, CompactPreOrderWorkedOutByHand) {
  RecordingSink sink;
  std::vector<StreamIndex> original;
  stream_indexed_mesh(small_mesh(), sink, &original);
  // F0 introduces 3, 1, 4 as stream vertices 0, 1, 2 and is the last use of 3 (stream 0).
  // F1 introduces 0 as stream 3. F2 introduces 2 as stream 4 and finalizes, in corner order,
  // 0, 2, 4, 1 = stream 3, 4, 2, 1. Vertex 5 follows, finalized at once.
  const Events expected = {"begin",        "v 3 13 23", "v 1 11 21", "v 4 14 24", "f 0 1 2", "x 0",
                           "v 0 10 20",    "f 2 1 3",   "v 2 12 22", "f 3 4 2 1", "x 3",     "x 4",
                           "x 2",          "x 1",       "v 5 15 25", "x 5",       "end"};
  EXPECT_EQ(sink.events, expected);
  EXPECT_EQ(original, (std::vector<StreamIndex>{3, 1, 4, 0, 2, 5}));
  EXPECT_EQ(sink.header.vertex_count, 6u);
  EXPECT_EQ(sink.header.face_count, 3u);
  EXPECT_EQ(sink.header.bounding_box, (BoundingBox{{0, 10, 20}, {5, 15, 25}}));
  EXPECT_EQ(sink.header.position_type, ScalarType::float32);
  EXPECT_EQ(sink.header.comments, (std::vector<std::string>{"small"}));
}

TEST(StreamInterleave, AsStoredKeepsTheFileOrder) {
  RecordingSink sink;
  stream_indexed_mesh_as_stored(small_mesh(), sink);
  const Events expected = {"begin",     "v 0 10 20", "v 1 11 21", "v 2 12 22", "v 3 13 23", "v 4 14 24",
                           "v 5 15 25", "x 5",       "f 3 1 4",   "x 3",       "f 4 1 0",   "f 0 2 4 1",
                           "x 0",       "x 2",       "x 4",       "x 1",       "end"};
  EXPECT_EQ(sink.events, expected);
}

TEST(StreamInterleave, TwoPassesOverEventsGiveTheSameStream) {
  const IndexedMesh mesh = small_mesh();
  RecordingSink direct;
  stream_indexed_mesh(mesh, direct);
  RecordingSink two_pass;
  std::vector<StreamIndex> original;
  stream_indexed_events([&](MeshSink& sink) { emit_mesh(mesh, sink); }, two_pass, &original);
  EXPECT_EQ(two_pass.events, direct.events);
  EXPECT_EQ(two_pass.header, direct.header);
  EXPECT_EQ(original, (std::vector<StreamIndex>{3, 1, 4, 0, 2, 5}));

  // Without positions (enough for metrics and layouts): the same stream with zero positions.
  IndexedStreamer streamer(false);
  emit_mesh(mesh, streamer.first_pass());
  RecordingSink zeros;
  emit_mesh(mesh, streamer.second_pass(zeros));
  ASSERT_EQ(zeros.events.size(), direct.events.size());
  EXPECT_EQ(zeros.events[1], "v 0 0 0");
  EXPECT_EQ(zeros.events[4], "f 0 1 2");

  // A reader that restarts (OBJ found to be 0-based) restarts at the same point in both passes:
  // nothing reaches the stream before the restart of the second pass, and the first pass's
  // warnings (the reason for the restart among them) reach the stream after begin.
  const auto replay = [&](MeshSink& sink) {
    sink.vertex(VertexRecord{{7, 7, 7}, {}});
    sink.warning("0-based indices");
    sink.restart();
    sink.warning("read again");
    emit_mesh(mesh, sink);
  };
  IndexedStreamer restarted;
  replay(restarted.first_pass());
  struct Warnings final : StreamSink {
    void vertex(const std::array<double, 3>&) override {}
    void face(std::span<const StreamIndex>) override {}
    void finalize(StreamIndex) override {}
    void warning(const std::string& message) override { seen.push_back(message); }
    std::vector<std::string> seen;
  } warnings;
  RecordingSink after_restart;
  StreamTee both({&after_restart, &warnings});
  replay(restarted.second_pass(both));
  EXPECT_EQ(after_restart.events, direct.events);
  EXPECT_EQ(warnings.seen, (std::vector<std::string>{"0-based indices", "read again"}));
  // A second pass restarting where the first did not is a changed input.
  IndexedStreamer once;
  emit_mesh(mesh, once.first_pass());
  RecordingSink unused;
  EXPECT_EQ(error_of([&] { replay(once.second_pass(unused)); }),
            "the input changed between the two passes of the interleaving");

  // A second pass that differs from the first is an error, not a wrong stream.
  IndexedStreamer changed;
  emit_mesh(mesh, changed.first_pass());
  IndexedMesh other = mesh;
  const IndexedMesh::Index extra[] = {0, 1, 2};
  other.add_face(extra);
  RecordingSink ignored;
  EXPECT_EQ(error_of([&] { emit_mesh(other, changed.second_pass(ignored)); }),
            "the input changed between the two passes of the interleaving");
}

TEST(StreamInterleave, BadIndicesAreErrors) {
  IndexedMesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const IndexedMesh::Index bad[] = {0, 1, 9};
  mesh.add_face(bad);
  RecordingSink sink;
  EXPECT_EQ(error_of([&] { stream_indexed_mesh(mesh, sink); }),
            "element 0: face references vertex 9, but the mesh has 3 vertices");
  EXPECT_EQ(error_of([&] { stream_indexed_events([&](MeshSink& s) { emit_mesh(mesh, s); }, sink); }),
            "element 0: face references vertex 9, which is not defined before it");
}

// The mesh as the stream renumbers it: vertex s of the result is vertex original[s] of `mesh`.
IndexedMesh renumbered(const IndexedMesh& mesh, const std::vector<StreamIndex>& original) {
  std::vector<StreamIndex> stream_of(mesh.vertex_count());
  for (std::size_t s = 0; s < original.size(); ++s) stream_of[original[s]] = static_cast<StreamIndex>(s);
  IndexedMesh result;
  result.position_type = mesh.position_type;
  result.comments = mesh.comments;
  for (const StreamIndex o : original) result.positions.push_back(mesh.positions[o]);
  std::vector<IndexedMesh::Index> face;
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    face.clear();
    for (const auto v : mesh.face(f)) face.push_back(stream_of[v]);
    result.add_face(face);
  }
  return result;
}

// indexed -> SMA -> SMB -> indexed, all in memory.
IndexedMesh through_sma_and_smb(const IndexedMesh& mesh, std::vector<StreamIndex>& original,
                                std::vector<std::string>& smb_warnings, std::string& smb) {
  std::string sma;
  {
    auto writer = open_stream_writer(sma, StreamFormat::sma);
    stream_indexed_mesh(mesh, *writer, &original);
  }
  {
    auto writer = open_stream_writer(smb, StreamFormat::smb);
    read_stream_bytes(sma, "m.sma", StreamFormat::sma, *writer);
    smb_warnings = writer->warnings();
  }
  MeshBuilder builder;
  StreamToMesh adapter(builder);
  read_stream_bytes(smb, "m.smb", StreamFormat::smb, adapter);
  return builder.take();
}

TEST(StreamRoundTrip, IndexedSmaSmbIndexedIsExact) {
  IndexedMesh mesh = small_mesh();
  // A degenerate face (vertex 2 twice) is kept too.
  const IndexedMesh::Index degenerate[] = {2, 0, 2};
  mesh.add_face(degenerate);
  std::vector<StreamIndex> original;
  std::vector<std::string> warnings;
  std::string smb;
  const IndexedMesh back = through_sma_and_smb(mesh, original, warnings, smb);
  EXPECT_EQ(back, renumbered(mesh, original));
  EXPECT_EQ(smb[0], '\x50');  // the quad makes it polygon SMB
  // The unreferenced vertex's finalization has no place in SMB.
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0].substr(0, 15), "1 finalizations");
}

TEST(StreamRoundTrip, LargerShuffledTriangleMesh) {
  // A 30 x 20 grid of triangles in random face order with float positions: many blocks, long
  // relative indices, plain SMB.
  std::mt19937 random(7);
  std::uniform_real_distribution<float> noise(-1, 1);
  IndexedMesh mesh;
  mesh.position_type = ScalarType::float32;
  const int nx = 30, ny = 20;
  for (int y = 0; y <= ny; ++y)
    for (int x = 0; x <= nx; ++x) mesh.positions.push_back({x + noise(random) * 0.1f, y + noise(random), noise(random)});
  std::vector<std::array<IndexedMesh::Index, 3>> faces;
  for (int y = 0; y < ny; ++y)
    for (int x = 0; x < nx; ++x) {
      const IndexedMesh::Index a = y * (nx + 1) + x, b = a + 1, c = a + nx + 1, d = c + 1;
      faces.push_back({a, b, d});
      faces.push_back({a, d, c});
    }
  std::shuffle(faces.begin(), faces.end(), random);
  for (const auto& f : faces) mesh.add_face(f);
  std::vector<StreamIndex> original;
  std::vector<std::string> warnings;
  std::string smb;
  const IndexedMesh back = through_sma_and_smb(mesh, original, warnings, smb);
  EXPECT_EQ(back, renumbered(mesh, original));
  EXPECT_EQ(smb[0], '\0');
  EXPECT_TRUE(warnings.empty());
  // The stream is compact pre-order and keeps the face order.
  StreamMetricsSink metrics;
  read_stream_bytes(smb, "m.smb", StreamFormat::smb, metrics);
  EXPECT_TRUE(metrics.metrics().compact);
  EXPECT_EQ(metrics.metrics().faces, faces.size());
}

TEST(StreamRoundTrip, PostOrderStreamToMesh) {
  MeshBuilder builder;
  StreamToMesh adapter(builder);
  read_stream_bytes("f 1 2 3\nf 2 4 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n", "c.sma", StreamFormat::sma, adapter);
  const IndexedMesh mesh = builder.take();
  EXPECT_EQ(mesh.positions, (std::vector<std::array<double, 3>>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}));
  EXPECT_EQ(mesh.face_vertices, (std::vector<IndexedMesh::Index>{0, 1, 2, 1, 3, 2}));
}

TEST(StreamFiles, WriteReadAndDetect) {
  const IndexedMesh mesh = small_mesh();
  const std::string dir = testing::TempDir();
  std::vector<StreamIndex> original;
  for (const StreamFormat format : {StreamFormat::sma, StreamFormat::smb}) {
    // The content decides, whatever the name says.
    const std::string path = dir + "/stream-" + std::string(stream_format_name(format)) + ".bin";
    {
      auto writer = open_stream_writer(path, format);
      stream_indexed_mesh(mesh, *writer, &original);
    }
    RecordingSink sink;
    const StreamReadResult result = read_stream(path, sink);
    EXPECT_EQ(result.format, format);
    EXPECT_EQ(result.vertices, 6u);
    EXPECT_EQ(result.faces, 3u);
    EXPECT_TRUE(result.polygons);
    EXPECT_EQ(sink.header.source, path);
    EXPECT_EQ(load_stream_mesh(path), renumbered(mesh, original));
    std::remove(path.c_str());
  }
  EXPECT_EQ(stream_format_from_extension("a/b.SMA"), StreamFormat::sma);
  EXPECT_EQ(stream_format_from_extension("b.smb"), StreamFormat::smb);
  EXPECT_EQ(stream_format_from_extension("b.sm"), std::nullopt);
  EXPECT_EQ(stream_format_from_extension("dir.smb/file"), std::nullopt);
  const std::string missing = dir + "/no-such-stream.sma";
  RecordingSink sink;
  EXPECT_EQ(error_of([&] { read_stream(missing, sink); }),
            missing + ": cannot open: No such file or directory");
}

TEST(StreamFilters, ValidatorPassesValidStreamsOn) {
  RecordingSink sink;
  StreamValidator validator(sink);
  stream_indexed_mesh(small_mesh(), validator);
  RecordingSink direct;
  stream_indexed_mesh(small_mesh(), direct);
  EXPECT_EQ(sink.events, direct.events);
  // Post-order and unordered streams are valid too, unless an order is required.
  RecordingSink post;
  StreamValidator post_validator(post, StreamOrder::post);
  test::replay({"f 0 1 2", "v 0 0 0", "x 0", "v 1 0 0", "x 1", "v 0 1 0", "x 2"}, post_validator);
  EXPECT_EQ(post.events.size(), 9u);
}

TEST(StreamFilters, ValidatorErrors) {
  auto run = [](const Events& events, StreamOrder required = StreamOrder::none) {
    RecordingSink sink;
    StreamValidator validator(sink, required);
    StreamHeader header;
    header.source = "s";
    return error_of([&] { test::replay(events, validator, header); });
  };
  const Events three = {"v 0 0 0", "v 1 0 0", "v 0 1 0"};
  auto with = [&](std::initializer_list<std::string> more) {
    Events events = three;
    events.insert(events.end(), more);
    return events;
  };
  EXPECT_EQ(run(with({"f 0 1 2", "x 0", "f 0 1 2"})), "s: element 4: face references vertex 0, which was already finalized");
  EXPECT_EQ(run(with({"x 1", "x 1"})), "s: element 3: cannot finalize vertex 1: it was already finalized");
  EXPECT_EQ(run(with({"x 7"})), "s: element 3: cannot finalize vertex 7: it has not been read yet");
  EXPECT_EQ(run(with({"f 0 1 5", "x 5"})), "s: element 4: cannot finalize vertex 5: it has not been read yet");
  EXPECT_EQ(run(with({"f 0 1 5"})), "s: element 4: vertex 5 is referenced but never read");
  EXPECT_EQ(run(with({"f 0 1 5"}), StreamOrder::pre),
            "s: element 3: face references vertex 5, which has not been read yet (pre-order stream)");
  EXPECT_EQ(run(with({"f 0 1 2"}), StreamOrder::post),
            "s: element 3: face references vertex 0 after it was read (a post-order stream finalizes on reading)");
  RecordingSink sink;
  StreamValidator validator(sink);
  validator.begin({});
  EXPECT_EQ(error_of([&] { validator.face({}); }), "element 0: a face without vertices");
  const StreamIndex beyond[] = {0, 1, 4294967295u};
  EXPECT_EQ(error_of([&] { validator.face(beyond); }), "element 0: face references vertex 4294967295, beyond any stream");
}

TEST(StreamFilters, TeeSendsEveryEventToEverySink) {
  RecordingSink a, b;
  StreamTee tee({&a, &b});
  stream_indexed_mesh(small_mesh(), tee);
  EXPECT_EQ(a.events, b.events);
  EXPECT_EQ(a.events.size(), 17u);

  // A filter that drops finalization, composed before a writer: the writer no longer folds.
  struct DropFinalize final : StreamFilter {
    using StreamFilter::StreamFilter;
    void finalize(StreamIndex) override {}
  };
  std::string text;
  auto writer = open_stream_writer(text, StreamFormat::sma);
  DropFinalize filter(*writer);
  test::replay({"v 0 0 0", "v 1 0 0", "v 0 1 0", "f 0 1 2", "x 0"}, filter);
  EXPECT_EQ(text, "# nverts -1\n# nfaces -1\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
}

}  // namespace
}  // namespace ps

namespace ps {
namespace {

// Hostile input: byte mutations of valid SMA and SMB files either read (validly: the metrics
// accept the events) or throw ps::Error; nothing else escapes, nothing crashes.
TEST(StreamHostileInput, MutatedFilesReadOrFailCleanly) {
  IndexedMesh mesh;
  for (int i = 0; i < 12; ++i) mesh.positions.push_back({i * 0.5, (i % 3) * 0.25, 1.0});
  for (IndexedMesh::Index i = 0; i + 2 < 12; ++i) {
    const IndexedMesh::Index f[] = {i, i + 1, i + 2};
    mesh.add_face(f);
  }
  const IndexedMesh::Index quad[] = {0, 3, 6, 9};
  mesh.add_face(quad);
  std::mt19937 random(2005);
  for (const StreamFormat format : {StreamFormat::sma, StreamFormat::smb}) {
    std::string original;
    {
      auto writer = open_stream_writer(original, format);
      stream_indexed_mesh(mesh, *writer);
    }
    int read = 0, failed = 0;
    for (int trial = 0; trial < 3000; ++trial) {
      std::string bytes = original;
      const int edits = 1 + static_cast<int>(random() % 4);
      for (int e = 0; e < edits; ++e) {
        const std::size_t at = random() % bytes.size();
        switch (random() % 4) {
          case 0: bytes[at] = static_cast<char>(random()); break;
          case 1: bytes.erase(at, 1 + random() % 8); break;
          case 2: bytes.insert(at, 1, static_cast<char>(random())); break;
          default: bytes.resize(at); break;
        }
        if (bytes.empty()) bytes.push_back('x');
      }
      StreamMetricsSink metrics;
      StreamValidator validator(metrics);
      try {
        read_stream_bytes(bytes, "m", format, validator);
        ++read;
      } catch (const Error&) {
        ++failed;
      }
    }
    EXPECT_GT(failed, 0);
    EXPECT_EQ(read + failed, 3000);
  }
}

}  // namespace
}  // namespace ps
