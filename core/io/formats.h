#pragma once
// Internal to core/io: one reader and one writer per format family, dispatched by io.cpp.
// Each reader parses `bytes` (a mapped file or a caller's buffer; `name` is for messages),
// pushes events into `sink` and returns its warnings. Each writer is a MeshSink over an
// AtomicOutputFile that commits on end().
// The readers of the formats that hold huge meshes (OBJ, SMF, PLY) take an optional
// PageReleaser: they report their progress through the bytes to it, so that a mapped file's
// pages behind them leave memory and reading a file larger than memory stays bounded.

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/input.h"
#include "core/io/io.h"

namespace ps::io {

// OBJ and SMF share one parser (SMF is OBJ's subset with its own header lines).
std::vector<std::string> read_obj(std::string_view bytes, const std::string& name, MeshSink& sink,
                                  PageReleaser* releaser = nullptr);
std::vector<std::string> read_smf(std::string_view bytes, const std::string& name, MeshSink& sink,
                                  PageReleaser* releaser = nullptr);
std::vector<std::string> read_off(std::string_view bytes, const std::string& name, MeshSink& sink);
// Any PLY encoding; the header decides.
std::vector<std::string> read_ply(std::string_view bytes, const std::string& name, MeshSink& sink,
                                  PageReleaser* releaser = nullptr);
// ASCII or binary; the content decides.
std::vector<std::string> read_stl(std::string_view bytes, const std::string& name, MeshSink& sink);
// stl_binary when the size is exactly that of the triangle count the bytes declare, stl_ascii
// when they start with "solid" and are text naming a facet or the end of the solid, else
// nullopt. read_stl and detect_format share it.
std::optional<MeshFormat> sniff_stl(std::string_view bytes);

std::unique_ptr<MeshSink> open_obj_writer(const std::string& path);
std::unique_ptr<MeshSink> open_smf_writer(const std::string& path);
std::unique_ptr<MeshSink> open_off_writer(const std::string& path);
std::unique_ptr<MeshSink> open_ply_writer(const std::string& path, MeshFormat encoding);
std::unique_ptr<MeshSink> open_stl_writer(const std::string& path, MeshFormat encoding);

}  // namespace ps::io
