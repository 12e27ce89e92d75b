// Meshes through assimp: node transforms are applied, as OMPL.app does;
// only the mesh file itself is read, and only when it is a regular file of a
// size assimp can load in bounded memory.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "files.h"
#include "rsec/io/errors.h"
#include "rsec/io/mesh_loader.h"
#include "worlds.h"

namespace rsec {
namespace {

// COLLADA with one triangle instanced twice: at the root, and in a child
// node (translate 1 0 0) of a translated parent (translate 10 20 30).
const char* kDae = R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Y_UP</up_axis></asset>
  <library_geometries>
    <geometry id="tri" name="tri"><mesh>
      <source id="tri-pos">
        <float_array id="tri-pos-array" count="9">0 0 0 1 0 0 0 1 0</float_array>
        <technique_common><accessor source="#tri-pos-array" count="3" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
        </accessor></technique_common>
      </source>
      <vertices id="tri-vtx"><input semantic="POSITION" source="#tri-pos"/></vertices>
      <triangles count="1"><input semantic="VERTEX" source="#tri-vtx" offset="0"/><p>0 1 2</p></triangles>
    </mesh></geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene">
      <node id="plain" name="plain"><instance_geometry url="#tri"/></node>
      <node id="parent" name="parent"><translate>10 20 30</translate>
        <node id="child" name="child"><translate>1 0 0</translate><instance_geometry url="#tri"/></node>
      </node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)";

TEST(MeshLoader, AppliesNodeTransformsAccumulatedFromTheRoot) {
  test::TempDir dir;
  dir.write("two.dae", kDae);
  const TriangleMesh m = loadMesh(dir.file("two.dae"));
  ASSERT_EQ(m.triangles.size(), 2u);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
  for (const auto& v : m.vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  EXPECT_TRUE(lo.isApprox(Eigen::Vector3d(0, 0, 0)));
  EXPECT_TRUE(hi.isApprox(Eigen::Vector3d(12, 21, 30)));  // child: (11..12, 20..21, 30)
}

TEST(MeshLoader, ObjFilesOfTheBuiltinScenariosLoad) {
  const TriangleMesh m = loadMesh(std::string(RSEC_DATA_DIR) + "/scenarios/bugtrap_robot.obj");
  EXPECT_EQ(m.triangles.size(), 12u);
  EXPECT_TRUE(m.vertexMean().isZero(1e-9));  // the rod is centred
}

TEST(MeshLoader, MissingFileIsAnInputError) {
  EXPECT_THROW(loadMesh("/nonexistent/robot.dae"), InputError);
}

TEST(MeshLoader, DevicesFifosAndDirectoriesAreRefusedWithoutReadingThem) {
  test::TempDir dir;
  ASSERT_EQ(mkfifo(dir.file("fifo.obj").c_str(), 0600), 0);
  for (const std::string& path : {std::string("/dev/zero"), dir.file("fifo.obj"), dir.file("")})
    EXPECT_NE(test::inputErrorOf([&] { loadMesh(path); }).find("not a regular file"), std::string::npos) << path;
}

// An OBJ's material library may name any file: assimp opens none but the
// mesh (a FIFO would block it forever, /etc/passwd would be read).
TEST(MeshLoader, OnlyTheMeshFileItselfIsOpened) {
  test::TempDir dir;
  ASSERT_EQ(mkfifo(dir.file("blocks.mtl").c_str(), 0600), 0);
  for (const std::string& lib : {std::string("blocks.mtl"), std::string("/etc/passwd")}) {
    dir.write("tri.obj", "mtllib " + lib + "\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl a\nf 1 2 3\n");
    EXPECT_EQ(loadMesh(dir.file("tri.obj")).triangles.size(), 1u) << lib;
  }
}

TEST(MeshLoader, AFileBeyondTheSizeLimitIsRefusedBeforeLoading) {
  test::TempDir dir;
  std::filesystem::resize_file((std::ofstream(dir.file("big.stl")), dir.file("big.stl")), 3u << 20);
  setenv("RSEC_MAX_MESH_MB", "2", 1);
  EXPECT_NE(test::inputErrorOf([&] { loadMesh(dir.file("big.stl")); }).find("3 MB, beyond the limit of 2 MB"),
            std::string::npos);
  setenv("RSEC_MAX_MESH_MB", "two", 1);
  EXPECT_NE(test::inputErrorOf([&] { loadMesh(dir.file("big.stl")); }).find("RSEC_MAX_MESH_MB"), std::string::npos);
  unsetenv("RSEC_MAX_MESH_MB");
}

}  // namespace
}  // namespace rsec
