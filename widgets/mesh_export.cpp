#include "widgets/mesh_export.h"

#include <QFileInfo>

#include "core/common/output.h"
#include "core/io/io.h"
#include "core/stream/stream.h"

namespace ps::gui {

std::vector<ExportFormat> export_formats() {
  return {ExportFormat::obj, ExportFormat::ply_binary, ExportFormat::ply_ascii, ExportFormat::off,
          ExportFormat::sma, ExportFormat::smb, ExportFormat::psc};
}

QString export_extension(ExportFormat format) {
  switch (format) {
    case ExportFormat::obj: return QStringLiteral("obj");
    case ExportFormat::ply_ascii:
    case ExportFormat::ply_binary: return QStringLiteral("ply");
    case ExportFormat::off: return QStringLiteral("off");
    case ExportFormat::sma: return QStringLiteral("sma");
    case ExportFormat::smb: return QStringLiteral("smb");
    case ExportFormat::psc: return QStringLiteral("psc");
  }
  return {};
}

QString export_filter(ExportFormat format) {
  const char* name = "";
  switch (format) {
    case ExportFormat::obj: name = "OBJ"; break;
    case ExportFormat::ply_ascii: name = "PLY, ASCII"; break;
    case ExportFormat::ply_binary: name = "PLY, binary"; break;
    case ExportFormat::off: name = "OFF"; break;
    case ExportFormat::sma: name = "Streaming mesh, ASCII (SMA)"; break;
    case ExportFormat::smb: name = "Streaming mesh, binary (SMB)"; break;
    case ExportFormat::psc: name = "Compressed (Polystream)"; break;
  }
  return QStringLiteral("%1 (*.%2)").arg(QLatin1String(name), export_extension(format));
}

std::optional<ExportFormat> export_format_from_filter(const QString& filter) {
  for (const ExportFormat format : export_formats())
    if (export_filter(format) == filter) return format;
  return std::nullopt;
}

std::optional<ExportFormat> export_format_from_path(const QString& path) {
  const QString suffix = QFileInfo(path).suffix().toLower();
  for (const ExportFormat format : export_formats())  // binary PLY is listed before ASCII
    if (export_extension(format) == suffix) return format;
  return std::nullopt;
}

std::vector<std::string> export_mesh(const IndexedMesh& mesh, const std::string& path, ExportFormat format,
                                     const ConnectivityOptions& coding) {
  switch (format) {
    case ExportFormat::sma:
    case ExportFormat::smb: {
      const StreamFormat stream = format == ExportFormat::sma ? StreamFormat::sma : StreamFormat::smb;
      std::vector<std::string> lost = stream_unstorable(mesh, format == ExportFormat::sma ? StreamFormat::sma : StreamFormat::smb);
      const std::unique_ptr<StreamWriter> writer = open_stream_writer(path, stream);
      stream_indexed_mesh(mesh, *writer);
      for (const std::string& warning : writer->warnings()) lost.push_back(warning);
      return lost;
    }
    case ExportFormat::psc: {
      // The attribute section carries everything else: nothing is lost but the precision
      // the quantization asks for.
      const std::vector<std::uint8_t> bytes = write_coded_mesh(encode_mesh(mesh, coding));
      AtomicOutputFile out(path);
      out.write(bytes.data(), bytes.size());
      out.commit();
      return {};
    }
    case ExportFormat::obj:
    case ExportFormat::ply_ascii:
    case ExportFormat::ply_binary:
    case ExportFormat::off: break;
  }
  const MeshFormat mesh_format = format == ExportFormat::obj         ? MeshFormat::obj
                                 : format == ExportFormat::ply_ascii ? MeshFormat::ply_ascii
                                 : format == ExportFormat::off       ? MeshFormat::off
                                                                     : MeshFormat::ply_binary_le;
  IndexedMesh copy = mesh;
  std::vector<std::string> lost = drop_unstorable(copy, mesh_format);
  save_mesh(copy, path, mesh_format);
  return lost;
}

}  // namespace ps::gui
