// Reading and writing meshes and geometry. Every reader throws InputError("FILE: problem") on bad
// input; every writer writes a temporary file beside the target and renames it (no partial files).
#pragma once
#include <functional>
#include <string>
#include <string_view>

#include "ila/domain.hpp"
#include "ila/mesh.hpp"

namespace ila {

/// Read a mesh by extension: .msh (2.2 / 4.1, ASCII or binary), .vtu (ASCII, base64, appended,
/// zlib), .vtk (ASCII or binary), .obj, .off. Planar quad meshes, quad surfaces and hex meshes are
/// told apart by their elements and z. Tags are physical groups (MSH), the cell field "tag"
/// (VTK/VTU; meshio's "gmsh:physical" too) or OBJ groups "g tag_N"; names come from MSH only.
Mesh read_mesh(const std::string& path);
/// Write a mesh by extension: .msh (4.1; "name.msh22" or option below for 2.2), .vtu, .vtk,
/// .obj, .off (quad surfaces and planar meshes), .inp (Abaqus). Orientation is made consistent.
void write_mesh(const Mesh& mesh, const std::string& path);

/// Choices a writer cannot take from the extension alone.
struct WriteOptions {
  int msh_version = 41;  ///< Gmsh format of .msh output: 41 (4.1) or 22 (2.2); .msh22 forces 22
};
/// write_mesh with explicit options (throws InputError on an unsupported msh_version).
void write_mesh(const Mesh& mesh, const std::string& path, const WriteOptions& options);

/// Size function for boundary discretisation; empty = use the sizes written in the geometry.
using SizeFunction = std::function<double(Vec2)>;
/// Read a planar geometry (.geo, .step/.stp, .iges/.igs, .brep, .json polygon) and discretise its
/// boundary with `size` (or the file's own sizes), making the total segment count even and
/// remembering the curve of each segment.
Domain2D read_geometry_2d(const std::string& path, const SizeFunction& size);

/// Write `text` to `path` atomically (temporary file in the same folder, then rename).
void write_file_atomic(const std::string& path, const std::string& text);
/// Takes the successive pieces of a file being written (each appended to it as it comes).
using ChunkSink = std::function<void(std::string_view)>;
/// write_file_atomic of a text made piece by piece: `produce` is called once with a sink that
/// appends to the temporary file, so the whole text is never held in memory. If `produce`
/// throws, the temporary file is removed and the target left untouched.
void write_file_atomic(const std::string& path,
                       const std::function<void(const ChunkSink&)>& produce);

/// Remove the temporary files of write_file_atomic calls still in progress. Async-signal-safe
/// (only unlink() on names kept in static buffers): for SIGINT / SIGTERM handlers, which then
/// _exit() so that no partial or temporary file is left behind.
void remove_temporary_files() noexcept;

}  // namespace ila
