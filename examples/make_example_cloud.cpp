// Writes a branching example cloud: points on the surface of a random tree of tubes (depth 3,
// radii shrinking toward the tips), as "x y z" text. Usage: make_example_cloud OUT.xyz [POINTS]

#include <charconv>
#include <cstdlib>
#include <iostream>
#include <string>

#include "geoskel/error.hpp"
#include "geoskel/write.hpp"
#include "support/synthetic_shapes.hpp"

namespace {

void append_number(std::string& out, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::cerr << "usage: make_example_cloud OUT.xyz [POINTS]\n";
    return 2;
  }
  const std::size_t points = argc == 3 ? std::strtoul(argv[2], nullptr, 10) : 30000;
  geoskel::test::RandomTreeOptions tree;
  tree.depth = 3;
  tree.seed = 7;
  geoskel::test::SampleOptions sampling;
  sampling.point_count = points;
  sampling.seed = 1;
  const geoskel::PointCloud cloud =
      geoskel::test::sample_tube_surface(geoskel::test::random_tree(tree), sampling);
  std::string text = "# example branching tree made by geoskel's make_example_cloud\n";
  for (const geoskel::Vec3& p : cloud.points) {
    append_number(text, p.x);
    text += ' ';
    append_number(text, p.y);
    text += ' ';
    append_number(text, p.z);
    text += '\n';
  }
  try {
    geoskel::write_file_atomically(argv[1], text);
  } catch (const geoskel::Error& e) {
    std::cerr << "make_example_cloud: " << e.what() << "\n";
    return 1;
  }
  std::cerr << "make_example_cloud: " << cloud.size() << " points -> " << argv[1] << "\n";
  return 0;
}
