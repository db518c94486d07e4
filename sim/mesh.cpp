#include "sim/mesh.h"

namespace posebench::sim {

bool Mesh::IsValid(std::string* error) const {
  auto fail = [&](const std::string& m) {
    if (error) *error = "mesh '" + name + "': " + m;
    return false;
  };
  const std::size_t n = positions.size();
  if (n == 0) return fail("no vertices");
  if (normals.size() != n) return fail("normals must match positions");
  if (colors.size() != n) return fail("colors must match positions");
  if (!uvs.empty() && uvs.size() != n) return fail("uvs must be empty or match positions");
  if (!part_ids.empty() && part_ids.size() != n) return fail("part_ids must be empty or match positions");
  if (!skin.empty() && skin.size() != n) return fail("skin must be empty or match positions");
  if (indices.size() % 3 != 0) return fail("index count is not a multiple of 3");
  for (auto i : indices) {
    if (i >= n) return fail("index out of range");
  }
  if (!texture.empty() && texture.type() != CV_8UC3) return fail("texture must be BGR8");
  return true;
}

}  // namespace posebench::sim
