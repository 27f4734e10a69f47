// Writing pictures to files: one by its extension, or the four stage pictures of Figure 4.
#include <filesystem>
#include <string>
#include <vector>

#include "geoskel/error.hpp"
#include "geoskel/render.hpp"
#include "geoskel/write.hpp"
#include "read/file_extension.hpp"

namespace geoskel {
namespace {

std::string picture_bytes(const PointCloud& cloud, const Skeleton& skeleton,
                          const PointValues* values, const PictureOptions& options,
                          const std::string& extension, const std::string& path) {
  if (extension == ".svg") return render_svg(cloud, skeleton, values, options);
  if (extension == ".png") return encode_png(render_image(cloud, skeleton, values, options));
  throw Error(ErrorKind::kBadParams,
              "unknown picture extension '" + extension + "' (expected .svg or .png)", path);
}

}  // namespace

void write_picture(const PointCloud& cloud, const Skeleton& skeleton, const PointValues* values,
                   const PictureOptions& options, const std::string& path) {
  write_file_atomically(
      path, picture_bytes(cloud, skeleton, values, options, detail::lower_extension(path), path));
}

std::vector<std::string> write_stage_pictures(const PointCloud& cloud, const Skeleton& skeleton,
                                              const PointValues& values,
                                              const PictureOptions& options,
                                              const std::string& directory,
                                              const std::string& extension) {
  struct Stage {
    const char* name;
    const char* caption;
    PointColouring colouring;
    bool edges;
    bool nodes;
  };
  static constexpr Stage kStages[] = {
      {"1-distance-map", "distance map: points coloured by geodesic distance to the source",
       PointColouring::kDistance, false, false},
      {"2-level-sets", "level sets: points coloured by level (alternating colours)",
       PointColouring::kLevel, false, false},
      {"3-sections", "sections: points coloured by section, with the section centroids",
       PointColouring::kSection, false, true},
      {"4-linked-centroids", "linked centroids: the skeleton over the points",
       PointColouring::kLight, true, false},
  };
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error || !std::filesystem::is_directory(directory))
    throw Error(ErrorKind::kIo, "cannot create the directory", directory);
  // Every picture is made before any is written, so a failure leaves none behind.
  std::vector<std::pair<std::string, std::string>> files;
  for (const Stage& stage : kStages) {
    PictureOptions stage_options = options;
    stage_options.colouring = stage.colouring;
    stage_options.draw_edges = stage.edges;
    stage_options.draw_nodes = stage.nodes;
    stage_options.mark_branches = stage.edges;
    stage_options.caption = stage.caption;
    const std::string path =
        (std::filesystem::path(directory) / (std::string(stage.name) + extension)).string();
    files.emplace_back(path, picture_bytes(cloud, skeleton, &values, stage_options,
                                           detail::lower_extension(path), path));
  }
  std::vector<std::string> paths;
  for (const auto& [path, bytes] : files) {
    write_file_atomically(path, bytes);
    paths.push_back(path);
  }
  return paths;
}

}  // namespace geoskel
