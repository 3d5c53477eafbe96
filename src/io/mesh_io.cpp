// read_mesh / write_mesh: pick the format by extension, check the content matches it, and route
// every write through write_file_atomic.
#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>

#include "ila/io.hpp"
#include "io/format_detail.hpp"

namespace ila {

namespace {

/// The mesh formats ilamesh knows.
enum class Format { Unknown, Msh, Vtk, Vtu, Obj, Off, Inp };

const char* format_name(Format f) {
  switch (f) {
    case Format::Msh:
      return "Gmsh MSH";
    case Format::Vtk:
      return "VTK legacy";
    case Format::Vtu:
      return "VTK XML (.vtu)";
    case Format::Obj:
      return "Wavefront OBJ";
    case Format::Off:
      return "OFF";
    case Format::Inp:
      return "Abaqus input";
    default:
      return "unknown";
  }
}

std::string extension(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char ch) { return std::tolower(ch); });
  return e;
}

Format by_extension(const std::string& ext) {
  if (ext == ".msh" || ext == ".msh22" || ext == ".msh41") return Format::Msh;
  if (ext == ".vtk") return Format::Vtk;
  if (ext == ".vtu") return Format::Vtu;
  if (ext == ".obj") return Format::Obj;
  if (ext == ".off") return Format::Off;
  if (ext == ".inp") return Format::Inp;
  return Format::Unknown;
}

/// What the first bytes say the file is (Unknown when they do not say; OBJ has no signature).
Format by_content(std::string_view text) {
  std::size_t b = text.find_first_not_of(" \t\r\n");
  if (b == std::string_view::npos) return Format::Unknown;
  std::string_view t = text.substr(b);
  auto starts = [&](std::string_view s) { return t.substr(0, s.size()) == s; };
  if (starts("$MeshFormat")) return Format::Msh;
  if (starts("# vtk DataFile")) return Format::Vtk;
  if (starts("<?xml") || starts("<VTKFile")) return Format::Vtu;
  if (starts("OFF") || starts("COFF") || starts("NOFF")) return Format::Off;
  if (starts("*HEADING") || starts("*Heading") || starts("*NODE") || starts("*Node"))
    return Format::Inp;
  return Format::Unknown;
}

std::string read_all(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path + ": is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open: " + std::strerror(errno));
  std::string text;
  in.seekg(0, std::ios::end);
  std::streamoff size = in.tellg();
  if (size < 0) throw InputError(path + ": cannot read");
  text.resize(static_cast<std::size_t>(size));
  in.seekg(0);
  in.read(text.data(), size);
  if (!in) throw InputError(path + ": cannot read");
  return text;
}

const char* kReadable = ".msh, .vtk, .vtu, .obj, .off";

}  // namespace

Mesh read_mesh(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path + ": is a directory");
  std::string ext = extension(path);
  Format f = by_extension(ext);
  if (f == Format::Unknown)
    throw InputError(
        fmt::format("{}: unknown mesh extension '{}' (readable: {})", path, ext, kReadable));
  if (f == Format::Inp)
    throw InputError(
        fmt::format("{}: Abaqus .inp is written, not read (readable: {})", path, kReadable));
  std::string text = read_all(path);
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);  // UTF-8 byte-order mark
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw InputError(path + ": empty file");
  Format content = by_content(text);
  if (content != Format::Unknown && content != f)
    throw InputError(fmt::format("{}: content is {}, not {} (wrong extension?)", path,
                                 format_name(content), format_name(f)));
  switch (f) {
    case Format::Msh:
      return io::read_msh(text, path);
    case Format::Vtk:
      return io::read_vtk(text, path);
    case Format::Vtu:
      return io::read_vtu(text, path);
    case Format::Obj:
      return io::read_obj(text, path);
    default:
      return io::read_off(text, path);
  }
}

void write_mesh(const Mesh& mesh, const std::string& path) {
  write_mesh(mesh, path, WriteOptions{});
}

void write_mesh(const Mesh& mesh, const std::string& path, const WriteOptions& options) {
  std::string ext = extension(path);
  Format f = by_extension(ext);
  if (f == Format::Unknown)
    throw InputError(fmt::format(
        "{}: unknown mesh extension '{}' (writable: .msh, .msh22, .vtk, .vtu, .obj, .off, .inp)",
        path, ext));
  if (options.msh_version != 41 && options.msh_version != 22)
    throw InputError(
        fmt::format("{}: MSH version {} cannot be written (41 or 22)", path, options.msh_version));
  io::check_for_write(mesh, path);
  // A copy only when orienting changes something (the meshes ila makes are already oriented:
  // a copy of a large one is as big as the mesh).
  std::optional<Mesh> copy;
  if (!io::is_oriented(mesh)) copy = io::oriented(mesh);
  const Mesh& m = copy ? *copy : mesh;
  if (f == Format::Msh) {
    // Streamed: the text of a large mesh is bigger than the mesh itself.
    const int version = ext == ".msh22" ? 22 : ext == ".msh41" ? 41 : options.msh_version;
    write_file_atomic(path, [&](const ChunkSink& sink) { io::write_msh(m, version, sink); });
    return;
  }
  std::string text;
  switch (f) {
    case Format::Vtk:
      text = io::write_vtk(m);
      break;
    case Format::Vtu:
      text = io::write_vtu(m);
      break;
    case Format::Obj:
      text = io::write_obj(m, path);
      break;
    case Format::Off:
      text = io::write_off(m, path);
      break;
    default:
      text = io::write_inp(m);
      break;
  }
  write_file_atomic(path, text);
}

}  // namespace ila
