// A tiny ASCII msh 4.1 reader for the quality tests only (the real readers live in src/io): nodes,
// lines, quads and hexes; kind from the elements and z, as read_mesh documents it.
#pragma once
#include <fstream>
#include <ios>
#include <map>
#include <stdexcept>
#include <string>

#include "ila/mesh.hpp"

namespace ila::test {

/// Read an ASCII msh 4.1 file written by gmsh (or by tests/data/quality/make_fixtures.py).
inline Mesh read_msh41(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  Mesh m;
  std::map<long, Index> index;  // node tag -> node index
  std::string word;
  while (in >> word) {
    if (word == "$Nodes") {
      long blocks = 0, count = 0, lo = 0, hi = 0;
      in >> blocks >> count >> lo >> hi;
      for (long b = 0; b < blocks; ++b) {
        int dim = 0, tag = 0, parametric = 0;
        long n = 0;
        in >> dim >> tag >> parametric >> n;
        std::vector<long> tags(static_cast<std::size_t>(n));
        for (auto& t : tags) in >> t;
        for (long t : tags) {
          Vec3 p;
          in >> p.x >> p.y >> p.z;
          double uv = 0;
          for (int k = 0; parametric && k < dim; ++k) in >> uv;
          index[t] = m.add_node(p);
        }
      }
    } else if (word == "$Elements") {
      long blocks = 0, count = 0, lo = 0, hi = 0;
      in >> blocks >> count >> lo >> hi;
      for (long b = 0; b < blocks; ++b) {
        int dim = 0, tag = 0, type = 0;
        long n = 0;
        in >> dim >> tag >> type >> n;
        const int nodes = type == 1 ? 2 : type == 3 ? 4 : type == 5 ? 8 : type == 15 ? 1 : -1;
        if (nodes < 0) throw std::runtime_error(path + ": unsupported element type");
        for (long e = 0; e < n; ++e) {
          long etag = 0, v[8] = {};
          in >> etag;
          for (int k = 0; k < nodes; ++k) in >> v[k];
          if (type == 1) {
            m.segs.push_back({index.at(v[0]), index.at(v[1])});
            m.seg_tags.push_back(tag);
          } else if (type == 3) {
            m.quads.push_back({index.at(v[0]), index.at(v[1]), index.at(v[2]), index.at(v[3])});
            m.quad_tags.push_back(tag);
          } else if (type == 5) {
            Hex h;
            for (int k = 0; k < 8; ++k) h[k] = index.at(v[k]);
            m.hexes.push_back(h);
            m.hex_tags.push_back(tag);
          }
        }
      }
    }
  }
  if (!m.hexes.empty()) {
    m.kind = MeshKind::Volume;
  } else {
    bool flat = true;
    for (const Vec3& p : m.nodes) flat = flat && p.z == 0;
    m.kind = flat ? MeshKind::Planar : MeshKind::Surface;
  }
  return m;
}

}  // namespace ila::test

namespace ila::test {

/// Write the domain elements of mesh (quads, or hexes for volumes) as ASCII msh 4.1, one entity,
/// keeping the element orientation exactly as given (write_mesh would make it consistent).
inline void write_msh41(const Mesh& m, const std::string& path) {
  std::ofstream out(path);
  out.precision(17);
  const bool vol = m.kind == MeshKind::Volume;
  const int dim = vol ? 3 : 2;
  const std::size_t n = m.nodes.size(), e = vol ? m.hexes.size() : m.quads.size();
  out << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Entities\n0 0 " << (vol ? "0 1" : "1 0")
      << "\n1 0 0 0 1 1 1 0 0\n$EndEntities\n";
  out << "$Nodes\n1 " << n << " 1 " << n << "\n" << dim << " 1 0 " << n << "\n";
  for (std::size_t i = 0; i < n; ++i) out << i + 1 << "\n";
  for (const Vec3& p : m.nodes) out << p.x << " " << p.y << " " << p.z << "\n";
  out << "$EndNodes\n$Elements\n1 " << e << " 1 " << e << "\n"
      << dim << " 1 " << (vol ? 5 : 3) << " " << e << "\n";
  for (std::size_t k = 0; k < e; ++k) {
    out << k + 1;
    if (vol) {
      for (Index v : m.hexes[k]) out << " " << v + 1;
    } else {
      for (Index v : m.quads[k]) out << " " << v + 1;
    }
    out << "\n";
  }
  out << "$EndElements\n";
}

}  // namespace ila::test
