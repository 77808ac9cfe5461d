#pragma once
// File > Export: the shown mesh written in any format the core writes. Indexed formats go
// through core/io save_mesh (after drop_unstorable, whose reasons become warnings), streaming
// meshes through core/stream's writers (a compact pre-order stream in the mesh's face order),
// compressed files through core/connectivity (encode_mesh, write_coded_mesh). Every file is
// written atomically: a failed export leaves no partial file and the old one, if any, intact.

#include <QString>
#include <QStringList>

#include <optional>
#include <string>
#include <vector>

#include "core/connectivity/connectivity.h"
#include "core/mesh/mesh.h"

namespace ps::gui {

enum class ExportFormat : std::uint8_t { obj, ply_ascii, ply_binary, off, sma, smb, psc };

// Every format, in the order the dialog lists them.
std::vector<ExportFormat> export_formats();
// "OBJ (*.obj)", "PLY, binary (*.ply)", ...: the file dialog's filter for one format.
QString export_filter(ExportFormat format);
// "obj", "ply", "off", "sma", "smb", "psc".
QString export_extension(ExportFormat format);
// The format a dialog filter names, or a path's extension (".ply" is binary).
std::optional<ExportFormat> export_format_from_filter(const QString& filter);
std::optional<ExportFormat> export_format_from_path(const QString& path);

// Writes `mesh` to `path`; `coding` is used for .psc only. Returns what the format could not
// keep (one line each). Throws ps::Error (unwritable path, a mesh the format cannot hold).
std::vector<std::string> export_mesh(const IndexedMesh& mesh, const std::string& path, ExportFormat format,
                                     const ConnectivityOptions& coding = {});

}  // namespace ps::gui
