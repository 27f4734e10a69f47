// Tests for the VTK writers (.vtk legacy and .vtp XML): the exact text of a small branching
// skeleton, one polyline per branch sharing the branch node, and the cell data per branch.
// tests/write/read_back_with_vtk.py reads both back with VTK itself.
#include <gtest/gtest.h>

#include "geoskel/version.hpp"
#include "geoskel/write.hpp"
#include "write/write_test_util.hpp"

namespace geoskel {
namespace {

// A stem 0-1 that forks at node 1 into 1-2 and 1-3-4.
Skeleton fork_skeleton() {
  Skeleton skeleton;
  const std::vector<std::pair<Vec3, std::int32_t>> nodes = {
      {{0, 0, 0}, -1}, {{0, 0, 1}, 0}, {{1, 0, 2}, 1}, {{-1, 0, 2}, 1}, {{-2, 0, 2.5}, 3}};
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    SkeletonNode node;
    node.position = nodes[i].first;
    node.parent = nodes[i].second;
    node.radius = 0.5 - 0.1 * static_cast<double>(i);
    skeleton.nodes.push_back(node);
  }
  return skeleton;
}

TEST(WriteVtk, LegacyExactText) {
  const test::TempDir dir;
  write_skeleton(fork_skeleton(), dir.file("s.vtk"));
  EXPECT_EQ(test::read_bytes(dir.file("s.vtk")),
            std::string("# vtk DataFile Version 3.0\ngeoskel ") + kVersion +
                " skeletal curves\nASCII\nDATASET POLYDATA\nPOINTS 5 double\n"
                "0 0 0\n0 0 1\n1 0 2\n-1 0 2\n-2 0 2.5\n"
                "LINES 3 10\n2 0 1\n2 1 2\n3 1 3 4\n"
                "POINT_DATA 5\nSCALARS radius double 1\nLOOKUP_TABLE default\n"
                "0.5\n0.4\n0.3\n0.19999999999999996\n0.09999999999999998\n"
                "FIELD FieldData 1\ncomponent 1 5 int\n0\n0\n0\n0\n0\n"
                "CELL_DATA 3\nSCALARS branch_id int 1\nLOOKUP_TABLE default\n0\n1\n2\n"
                "FIELD FieldData 2\nparent_branch 1 3 int\n-1\n0\n0\n"
                "branch_order 1 3 int\n0\n1\n1\n");
}

TEST(WriteVtk, XmlPolyDataExactText) {
  const test::TempDir dir;
  write_skeleton(fork_skeleton(), dir.file("s.VTP"));
  EXPECT_EQ(test::read_bytes(dir.file("s.VTP")),
            std::string("<?xml version=\"1.0\"?>\n<!-- geoskel ") + kVersion +
                " skeletal curves -->\n"
                "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                "<PolyData>\n<Piece NumberOfPoints=\"5\" NumberOfVerts=\"0\" NumberOfLines=\"3\" "
                "NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
                "<PointData Scalars=\"radius\">\n"
                "<DataArray type=\"Float64\" Name=\"radius\" format=\"ascii\">\n"
                "0.5\n0.4\n0.3\n0.19999999999999996\n0.09999999999999998\n</DataArray>\n"
                "<DataArray type=\"Int32\" Name=\"component\" format=\"ascii\">\n"
                "0\n0\n0\n0\n0\n</DataArray>\n</PointData>\n"
                "<CellData Scalars=\"branch_id\">\n"
                "<DataArray type=\"Int32\" Name=\"branch_id\" format=\"ascii\">\n0\n1\n2\n"
                "</DataArray>\n"
                "<DataArray type=\"Int32\" Name=\"parent_branch\" format=\"ascii\">\n-1\n0\n0\n"
                "</DataArray>\n"
                "<DataArray type=\"Int32\" Name=\"branch_order\" format=\"ascii\">\n0\n1\n1\n"
                "</DataArray>\n</CellData>\n<Points>\n"
                "<DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\" "
                "format=\"ascii\">\n0 0 0\n0 0 1\n1 0 2\n-1 0 2\n-2 0 2.5\n</DataArray>\n"
                "</Points>\n<Lines>\n"
                "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n"
                "0\n1\n1\n2\n1\n3\n4\n</DataArray>\n"
                "<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n2\n4\n7\n"
                "</DataArray>\n</Lines>\n</Piece>\n</PolyData>\n</VTKFile>\n");
}

TEST(WriteVtk, EmptySkeletonHasNoCellData) {
  const test::TempDir dir;
  write_skeleton(Skeleton{}, dir.file("e.vtk"));
  const std::string text = test::read_bytes(dir.file("e.vtk"));
  EXPECT_NE(text.find("POINTS 0 double\nLINES 0 0\nPOINT_DATA 0\n"), std::string::npos);
  EXPECT_EQ(text.find("CELL_DATA"), std::string::npos);
}

TEST(WriteVtk, FormatByNameMatchesTheFile) {
  const test::TempDir dir;
  for (const std::string name : {"vtk", "vtp", "csv", "swc"}) {
    write_skeleton(fork_skeleton(), dir.file("s." + name));
    EXPECT_EQ(format_skeleton(fork_skeleton(), name), test::read_bytes(dir.file("s." + name)))
        << name;
    EXPECT_TRUE(is_skeleton_format(name));
  }
  EXPECT_FALSE(is_skeleton_format("stl"));
  EXPECT_EQ(skeleton_format_names(), "swc, json, ply, obj, vtk, vtp, csv");
  const auto error = test::catch_error([] { format_skeleton(Skeleton{}, "dxf"); });
  ASSERT_TRUE(error);
  EXPECT_EQ(error->kind(), ErrorKind::kBadParams);
}

}  // namespace
}  // namespace geoskel
