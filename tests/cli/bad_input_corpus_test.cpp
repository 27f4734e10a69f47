// The bad-input corpus: malformed and hostile files across every point-cloud format, made here
// (none committed), each run through `geoskel extract FILE -o out.swc`. Each must fail with a
// non-zero exit, one stderr line naming the file and the problem, no output or temporary file,
// in bounded time and memory (a lying header must not allocate what it claims). Then the
// degenerate clouds, each with its asserted outcome: a skeleton, or one clear message.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "cli/cli_test_fixture.hpp"
#include "support/synthetic_shapes.hpp"
#include "write/format_number.hpp"

namespace geoskel::test {
namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;  // ASan reserves terabytes of address space: no ulimit -v
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

constexpr double kMaxSeconds = kSanitized ? 20.0 : 2.0;
constexpr long kMaxResidentKiB = 1L << 20;   // 1 GiB
constexpr long kAddressSpaceKiB = 2L << 20;  // ulimit -v: 2 GiB, room for the thread stacks

// ---- byte builders ----------------------------------------------------------------------------

template <typename T>
std::string bytes_of(T value) {
  std::string out(sizeof(T), '\0');
  std::memcpy(out.data(), &value, sizeof(T));
  return out;
}

std::string repeat(const std::string& piece, std::size_t times) {
  std::string out;
  out.reserve(piece.size() * times);
  for (std::size_t i = 0; i < times; ++i) out += piece;
  return out;
}

const std::string kRingXyz =
    "1 0 0\n0.7 0.7 0.1\n0 1 0.2\n-0.7 0.7 0.3\n-1 0 0.4\n-0.7 -0.7 0.5\n0 -1 0.6\n0.7 -0.7 0.7\n";

std::string ply_header(const std::string& format, const std::string& count,
                       const std::string& properties =
                           "property float x\nproperty float y\n"
                           "property float z\n") {
  return "ply\nformat " + format + " 1.0\nelement vertex " + count + "\n" + properties +
         "end_header\n";
}

std::string binary_floats(std::size_t points, float value = 1.0f) {
  return repeat(bytes_of(value), 3 * points);
}

std::string pcd_header(const std::string& data, const std::string& points,
                       const std::string& width = "", const std::string& size = "4 4 4") {
  return "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE " + size +
         "\nTYPE F F F\nCOUNT 1 1 1\nWIDTH " + (width.empty() ? points : width) +
         "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + points + "\nDATA " + data + "\n";
}

/// A LAS 1.2 header (227 bytes) for point format 0 (20-byte records), then `body`.
std::string las_file(std::uint32_t point_count, const std::string& body,
                     std::uint8_t point_format = 0, std::uint16_t record_length = 20,
                     std::uint32_t data_offset = 227, double scale = 0.001) {
  std::string h = "LASF";
  h += bytes_of<std::uint16_t>(0) + bytes_of<std::uint16_t>(0) + std::string(16, '\0');
  h += std::string{'\1', '\2'} + std::string(64, '\0');
  h += bytes_of<std::uint16_t>(1) + bytes_of<std::uint16_t>(2026) + bytes_of<std::uint16_t>(227);
  h += bytes_of(data_offset) + bytes_of<std::uint32_t>(0);
  h += bytes_of(point_format) + bytes_of(record_length) + bytes_of(point_count);
  h += bytes_of(point_count) + std::string(16, '\0');
  for (int i = 0; i < 3; ++i) h += bytes_of(scale);
  for (int i = 0; i < 3; ++i) h += bytes_of(0.0);
  for (int i = 0; i < 3; ++i) h += bytes_of(1.0) + bytes_of(-1.0);
  return h + body;
}

std::string las_records(std::size_t count) {
  std::string out;
  for (std::size_t i = 0; i < count; ++i) {
    const auto v = static_cast<std::int32_t>(i * 100);
    out += bytes_of(v) + bytes_of(-v) + bytes_of(v / 2) + std::string(8, '\0');
  }
  return out;
}

std::string stl_binary(std::uint32_t claimed, std::size_t present) {
  std::string out = std::string(80, ' ') + bytes_of(claimed);
  for (std::size_t t = 0; t < present; ++t) {
    out += binary_floats(1, 0.0f);
    for (int v = 0; v < 3; ++v) out += bytes_of(float(t)) + bytes_of(float(v)) + bytes_of(1.0f);
    out += std::string(2, '\0');
  }
  return out;
}

std::string garbage(std::size_t size) {
  std::string out(size, '\0');
  std::uint32_t state = 12345;
  for (char& c : out) {
    state = state * 1664525u + 1013904223u;
    c = static_cast<char>(state >> 24);
  }
  return out;
}

// ---- the corpus -------------------------------------------------------------------------------

/// One hostile input: the file's name (its extension picks the reader), how to make it, and a
/// piece of the message that says what is wrong with it.
struct BadInput {
  std::string name;
  std::function<std::string()> bytes;  ///< nullptr: made by `make` instead (folders, missing)
  std::string problem;
  std::function<void(const std::string& path)> make = nullptr;
};

std::vector<BadInput> bad_inputs() {
  static const std::string xyz3 = "property float x\nproperty float y\nproperty float z\n";
  return {
      // PLY: truncated at every section
      {"empty.ply", [] { return std::string(); }, "empty file"},
      {"magic_only.ply", [] { return std::string("ply\n"); }, "header"},
      {"no_format_line.ply", [] { return std::string("ply\nelement vertex 1\nend_header\n"); },
       "format"},
      {"no_end_header.ply", [] { return ply_header("ascii", "8").substr(0, 60); }, "header"},
      {"truncated_ascii_body.ply", [] { return ply_header("ascii", "8") + "1 0 0\n0 1 0\n"; },
       "ends after 2 of 8 vertices"},
      {"truncated_binary_body.ply",
       [] { return ply_header("binary_little_endian", "8") + binary_floats(3); },
       "ends after 3 of 8"},
      {"truncated_mid_value.ply",
       [] { return ply_header("binary_big_endian", "2") + binary_floats(1) + "\1\2"; },
       "ends after 1 of 2"},
      // PLY: wrong, negative and huge counts
      {"negative_count.ply", [] { return ply_header("ascii", "-5") + kRingXyz; }, "count"},
      {"trillion_vertices_ascii.ply",
       [] { return ply_header("ascii", "1000000000000") + kRingXyz; }, "1000000000000"},
      {"trillion_vertices_binary.ply",
       [] { return ply_header("binary_little_endian", "1000000000000") + binary_floats(8); },
       "1000000000000"},
      {"count_overflows_64_bits.ply",
       [] { return ply_header("ascii", "18446744073709551616") + kRingXyz; }, "count"},
      {"huge_face_list.ply",
       [] {
         return "ply\nformat binary_little_endian 1.0\nelement vertex 3\n" + xyz3 +
                "element face 1\nproperty list uint int vertex_indices\nend_header\n" +
                binary_floats(3) + bytes_of<std::uint32_t>(4000000000u);
       },
       "ends after 0 of 1 face"},
      {"short_ascii_row.ply", [] { return ply_header("ascii", "3") + "1 2 3\n4 5\n"; }, "line"},
      // PLY: a body holding more than the header declares (the extra points would be lost)
      {"more_ascii_rows_than_declared.ply", [] { return ply_header("ascii", "3") + kRingXyz; },
       "line 11: more data after the 3 vertices the header declares"},
      {"more_binary_records_than_declared.ply",
       [] { return ply_header("binary_little_endian", "3") + binary_floats(8); },
       "more 60 bytes after the 3 vertices the header declares"},
      // PLY: bad fields and values
      {"non_numeric_field.ply", [] { return ply_header("ascii", "3") + "1 2 3\n4 abc 6\n7 8 9\n"; },
       "abc"},
      {"nan.ply", [] { return ply_header("ascii", "3") + "1 2 3\nnan 5 6\n7 8 9\n"; }, "finite"},
      {"infinity.ply", [] { return ply_header("ascii", "3") + "1 2 3\n4 inf 6\n7 8 9\n"; },
       "finite"},
      {"binary_nan.ply",
       [] {
         return ply_header("binary_little_endian", "3") + binary_floats(2) +
                binary_floats(1, std::nanf(""));
       },
       "finite"},
      {"no_x_property.ply",
       [] { return ply_header("ascii", "3", "property float y\nproperty float z\n") + kRingXyz; },
       "x"},
      {"unknown_format.ply", [] { return ply_header("binary_middle_endian", "3") + kRingXyz; },
       "binary_middle_endian"},
      {"unknown_property_type.ply",
       [] { return ply_header("ascii", "3", "property float128 x\n") + kRingXyz; }, "float128"},
      {"mixed_line_endings_bad_count.ply",
       [] {
         return "ply\r\nformat ascii 1.0\relement vertex 12\nproperty float x\r\nproperty float "
                "y\nproperty float z\rend_header\r\n" +
                kRingXyz;
       },
       "vertex"},
      {"random_bytes.ply", [] { return garbage(4096); }, "ply"},
      {"very_long_header_line.ply",
       [] { return "ply\nformat ascii 1.0\ncomment " + std::string(20 << 20, 'x'); }, "header"},
      // XYZ / CSV text
      {"only_comments.xyz", [] { return std::string("# nothing\n// here\n\n"); }, "no points"},
      {"two_columns.xyz", [] { return std::string("1 2\n3 4\n5 6\n"); }, "column"},
      {"non_numeric.xyz", [] { return kRingXyz + "1 2 zebra\n"; }, "zebra"},
      {"nan.xyz", [] { return kRingXyz + "nan 0 0\n"; }, "finite"},
      {"infinity.csv", [] { return "x,y,z\n1,2,3\n4,5,-inf\n"; }, "finite"},
      {"overflowing_number.xyz", [] { return kRingXyz + "1e999 0 0\n"; }, "1e999"},
      {"ragged_rows.csv", [] { return std::string("x,y,z\n1,2,3\n4,5\n6,7,8\n"); }, "line 3"},
      {"missing_named_column.csv", [] { return std::string("a,b\n1,2\n3,4\n"); }, "column"},
      {"mixed_line_endings.xyz", [] { return std::string("1 0 0\r\n0 1 0\r0 0 1\n2 2 x\r\n"); },
       "line"},
      {"binary_with_text_extension.xyz", [] { return garbage(3000); }, "not a number"},
      {"nul_bytes.txt", [] { return std::string("1 2 3\n4 5\0 6\n", 13); }, "line 2"},
      {"very_long_line.xyz", [] { return std::string(24 << 20, '7') + " 1 1\n"; }, "line 1"},
      {"very_long_number_list.xyz", [] { return repeat("1 ", 8 << 20) + "\n"; }, "identical"},
      // PCD
      {"no_data_line.pcd",
       [] {
         const std::string h = pcd_header("ascii", "3");
         return h.substr(0, h.find("DATA"));
       },
       "DATA"},
      {"trillion_points_binary.pcd",
       [] { return pcd_header("binary", "1000000000000") + binary_floats(8); }, "1000000000000"},
      {"negative_width.pcd", [] { return pcd_header("ascii", "8", "-8") + kRingXyz; }, "WIDTH"},
      {"truncated_binary.pcd", [] { return pcd_header("binary", "8") + binary_floats(5); },
       "bytes"},
      {"too_few_ascii_rows.pcd", [] { return pcd_header("ascii", "20") + kRingXyz; }, "20"},
      {"bad_field_size.pcd", [] { return pcd_header("ascii", "8", "", "3 4 4") + kRingXyz; },
       "SIZE"},
      {"compressed_lying_size.pcd",
       [] {
         return pcd_header("binary_compressed", "8") + bytes_of<std::uint32_t>(8) +
                bytes_of<std::uint32_t>(4000000000u) + std::string(8, '\1');
       },
       "size"},
      {"compressed_bad_back_reference.pcd",
       [] {
         // An LZF back reference (control byte 0xe0) before any output: it points outside.
         return pcd_header("binary_compressed", "2") + bytes_of<std::uint32_t>(3) +
                bytes_of<std::uint32_t>(24) + "\xe0\xff\xff";
       },
       "compress"},
      // LAS
      {"truncated_header.las", [] { return las_file(8, las_records(8)).substr(0, 100); }, "header"},
      {"truncated_records.las", [] { return las_file(8, las_records(3)); }, "bytes"},
      {"max_point_count.las", [] { return las_file(4294967295u, las_records(8)); }, "4294967295"},
      {"data_offset_past_end.las", [] { return las_file(8, las_records(8), 0, 20, 1u << 30); },
       "offset"},
      {"record_too_short.las", [] { return las_file(8, las_records(8), 0, 4); }, "record"},
      {"compressed_laz.las", [] { return las_file(8, las_records(8), 0x80); }, "decompress"},
      {"nan_scale.las", [] { return las_file(8, las_records(8), 0, 20, 227, std::nan("")); },
       "scale"},
      {"not_las.las", [] { return std::string("LASX") + garbage(400); }, "LASF"},
      // OBJ, OFF, STL
      {"no_vertices.obj", [] { return std::string("# only faces\nf 1 2 3\n"); }, "no points"},
      {"non_numeric_vertex.obj", [] { return std::string("v 1 2 3\nv 1 two 3\n"); }, "two"},
      {"short_vertex.obj", [] { return std::string("v 1 2 3\nv 1 2\n"); }, "line 2"},
      {"trillion_vertices.off", [] { return "OFF\n1000000000000 0 0\n" + kRingXyz; },
       "1000000000000"},
      {"truncated.off", [] { return "OFF\n20 0 0\n" + kRingXyz; }, "20"},
      {"negative_count.off", [] { return "OFF\n-3 0 0\n" + kRingXyz; }, "count"},
      {"missing_counts.off", [] { return std::string("OFF\n"); }, "count"},
      {"tiny_w.off", [] { return std::string("4OFF\n3 0 0\n0 0 0 1\n1 2 3 1e-310\n0 1 0 1\n"); },
       "line 4: non-finite coordinate after dividing by w = 1e-310"},
      {"zero_w.off", [] { return std::string("4OFF\n3 0 0\n0 0 0 1\n1 2 3 0\n0 1 0 1\n"); },
       "line 4: vertex at infinity (w = 0)"},
      {"max_triangles.stl", [] { return stl_binary(4294967295u, 2); }, "4294967295"},
      {"truncated_binary.stl", [] { return stl_binary(10, 3) + "\1\2\3"; }, "bytes"},
      {"truncated_ascii.stl",
       [] { return std::string("solid x\n facet normal 0 0 1\n  outer loop\n   vertex 1 2"); },
       "vertex"},
      {"nan_vertex.stl",
       [] {
         return std::string(
             "solid x\nfacet normal 0 0 1\nouter loop\nvertex 1 2 3\nvertex nan 1 "
             "1\nvertex 0 0 0\nendloop\nendfacet\nendsolid x\n");
       },
       "finite"},
      // Not files, or not clouds
      {"folder_named.ply", nullptr, "directory",
       [](const std::string& path) { std::filesystem::create_directory(path); }},
      {"empty_folder", nullptr, "extension",
       [](const std::string& path) { std::filesystem::create_directory(path); }},
      {"does_not_exist.xyz", nullptr, "cannot open", [](const std::string&) {}},
      {"unknown_extension.abc", [] { return kRingXyz; }, "abc"},
  };
}

class BadInputCorpusTest : public CliTest {
 protected:
  /// Largest resident size of any finished child so far (KiB): bash, and geoskel under it.
  static long children_max_resident_kib() {
    rusage usage{};
    ::getrusage(RUSAGE_CHILDREN, &usage);
    return usage.ru_maxrss;
  }

  /// `geoskel extract INPUT -o out.swc` under a 2 GiB address-space limit (except under ASan),
  /// with its wall time.
  int run_extract(const std::string& input, double& seconds) {
    const std::string limit =
        kSanitized ? std::string() : "ulimit -v " + std::to_string(kAddressSpaceKiB) + "; ";
    const auto start = std::chrono::steady_clock::now();
    const int status = run_shell("bash -c '" + limit + "exec " + GEOSKEL_CLI_PATH + " extract " +
                                 input + " -o " + path("out.swc") + "'");
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return status;
  }

  int run_shell(const std::string& command) {
    const std::string full = command + " >" + path("stdout.txt") + " 2>" + path("stderr.txt");
    const int status = std::system(full.c_str());
    stdout_ = slurp(path("stdout.txt"));
    stderr_ = slurp(path("stderr.txt"));
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  /// Files in the test folder other than the input and the captured output.
  std::vector<std::string> leftovers(const std::string& input_name) const {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(dir_)) {
      const std::string name = entry.path().filename().string();
      if (name != input_name && name != "stdout.txt" && name != "stderr.txt") names.push_back(name);
    }
    return names;
  }
};

TEST_F(BadInputCorpusTest, HasAtLeastFortyCases) { EXPECT_GE(bad_inputs().size(), 40u); }

TEST_F(BadInputCorpusTest, EachFailsWithOneLineNamingFileAndProblem) {
  for (const BadInput& bad : bad_inputs()) {
    SCOPED_TRACE(bad.name);
    const std::string input = path(bad.name);
    if (bad.bytes) write(bad.name, bad.bytes());
    if (bad.make) bad.make(input);
    double seconds = 0.0;
    const int status = run_extract(input, seconds);
    EXPECT_NE(status, 0) << stderr_;
    EXPECT_EQ(lines_of_stderr(), 1) << stderr_;
    EXPECT_NE(stderr_.find(input), std::string::npos) << stderr_;
    EXPECT_NE(stderr_.find(bad.problem), std::string::npos)
        << "want '" << bad.problem << "' in: " << stderr_;
    EXPECT_EQ(stderr_.rfind("geoskel: ", 0), 0u) << stderr_;
    EXPECT_TRUE(leftovers(bad.name).empty()) << leftovers(bad.name).front();
    EXPECT_LT(seconds, kMaxSeconds);
    std::filesystem::remove_all(input);
    std::filesystem::remove(path("out.swc"));  // so that one case's failure is not the next's
  }
  // ru_maxrss is the largest of all finished children: one bound covers every case.
  EXPECT_LT(children_max_resident_kib(), kMaxResidentKiB);
}

// ---- degenerate geometry ----------------------------------------------------------------------

std::string to_xyz(const std::vector<Vec3>& points) {
  std::string out;
  for (const Vec3& p : points) {
    detail::append_point(out, p);
    out += '\n';
  }
  return out;
}

std::vector<Vec3> tube_points(std::size_t count, double scale = 1.0, Vec3 shift = {}) {
  SampleOptions options;
  options.point_count = count;
  std::vector<Vec3> points = sample_tube_surface(cylinder(10.0, 1.0), options).points;
  for (Vec3& p : points) p = {p.x * scale + shift.x, p.y * scale + shift.y, p.z * scale + shift.z};
  return points;
}

struct DegenerateCloud {
  std::string name;
  std::function<std::vector<Vec3>()> points;
  std::string problem;  ///< empty: a skeleton is expected (exit 0); else the message's piece
};

std::vector<DegenerateCloud> degenerate_clouds() {
  return {
      {"one_point",
       [] {
         return std::vector<Vec3>{{1, 2, 3}};
       },
       "identical"},
      {"two_points",
       [] {
         return std::vector<Vec3>{{1, 2, 3}, {4, 5, 6}};
       },
       ""},  // one segment between them: a two-node skeleton
      {"all_identical",
       [] {
         return std::vector<Vec3>(500, Vec3{1, 2, 3});
       },
       "identical"},
      {"collinear",
       [] {
         std::vector<Vec3> points;
         for (int i = 0; i < 500; ++i) points.push_back({0.01 * i, 0.02 * i, -0.03 * i});
         return points;
       },
       ""},
      {"coplanar",
       [] {
         std::vector<Vec3> points;
         for (int i = 0; i < 40; ++i)
           for (int j = 0; j < 40; ++j) points.push_back({0.1 * i, 0.1 * j, 5.0});
         return points;
       },
       ""},
      {"duplicate_points",
       [] {
         std::vector<Vec3> points = tube_points(1500);
         const std::vector<Vec3> copy = points;
         points.insert(points.end(), copy.begin(), copy.end());
         return points;
       },
       ""},
      {"clusters_far_apart",
       [] {
         std::vector<Vec3> points = tube_points(1500);
         const std::vector<Vec3> far = tube_points(1500, 1.0, {1e5, 0, 0});
         points.insert(points.end(), far.begin(), far.end());
         return points;
       },
       ""},
      {"scale_1e-6", [] { return tube_points(3000, 1e-6); }, ""},
      {"scale_1e6", [] { return tube_points(3000, 1e6); }, ""},
  };
}

TEST_F(BadInputCorpusTest, DegenerateGeometryGivesSkeletonOrOneClearMessage) {
  for (const DegenerateCloud& cloud : degenerate_clouds()) {
    SCOPED_TRACE(cloud.name);
    const std::string input = path(cloud.name + ".xyz");
    write(cloud.name + ".xyz", to_xyz(cloud.points()));
    std::filesystem::remove(path("out.swc"));
    const int status = run("extract " + input + " -o " + path("out.swc") + " -q");
    if (cloud.problem.empty()) {
      EXPECT_EQ(status, 0) << stderr_;
      EXPECT_GT(slurp(path("out.swc")).size(), 0u);
    } else {
      EXPECT_NE(status, 0);
      EXPECT_EQ(lines_of_stderr(), 1) << stderr_;
      EXPECT_NE(stderr_.find(input), std::string::npos) << stderr_;
      EXPECT_NE(stderr_.find(cloud.problem), std::string::npos) << stderr_;
      EXPECT_FALSE(std::filesystem::exists(path("out.swc")));
    }
  }
}

}  // namespace
}  // namespace geoskel::test
