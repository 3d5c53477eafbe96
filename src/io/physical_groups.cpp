// apply_physical_groups (see ila/io.hpp): element tags from geometric entities to the file's
// physical groups, at output time (the fields' rules and the sweeps work on entity tags).
#include <set>

#include "ila/io.hpp"

namespace ila {

void apply_physical_groups(Mesh& m, const PhysicalGroups& groups) {
  m.normalise_tags();
  std::set<int> grouped_dims;
  for (const auto& [key, tag] : groups) grouped_dims.insert(key.first);
  std::vector<int>* tags[] = {&m.seg_tags, &m.quad_tags, &m.hex_tags};
  for (int dim = 1; dim <= 3; ++dim) {
    if (!grouped_dims.count(dim)) continue;
    for (int& t : *tags[dim - 1]) {
      const auto g = groups.find({dim, t});
      t = g == groups.end() ? 0 : g->second;
    }
  }
  std::map<std::pair<int, int>, std::string> names;
  for (const auto& [key, name] : m.names) {
    if (!grouped_dims.count(key.first)) {
      names.emplace(key, name);
      continue;
    }
    const auto g = groups.find(key);
    if (g != groups.end()) names.emplace(std::pair{key.first, g->second}, name);
  }
  m.names = std::move(names);
}

}  // namespace ila
