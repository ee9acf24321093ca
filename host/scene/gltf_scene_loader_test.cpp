#include "gltf_scene_loader.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include <unistd.h>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace shclip::host {
namespace {

using glm::dvec3;
using nlohmann::json;

const std::string kScenes = SHCLIP_SCENES_DIRECTORY;
// make_scenes.py's UV sphere: 32 segments around, 16 rings from pole to pole.
constexpr std::size_t kSphereTriangles = 2 * 32 * (16 - 1);
constexpr std::size_t kSphereVertices = 32 * (16 - 1) + 2;

// ---- A small glTF document to break in one place per test ---------------------------------------

std::string base64(const std::vector<std::uint8_t>& bytes) {
  static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string text;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t remaining = bytes.size() - i;
    const std::uint32_t chunk = (std::uint32_t{bytes[i]} << 16) |
                                (remaining > 1 ? std::uint32_t{bytes[i + 1]} << 8 : 0) |
                                (remaining > 2 ? std::uint32_t{bytes[i + 2]} : 0);
    text += alphabet[(chunk >> 18) & 63];
    text += alphabet[(chunk >> 12) & 63];
    text += remaining > 1 ? alphabet[(chunk >> 6) & 63] : '=';
    text += remaining > 2 ? alphabet[chunk & 63] : '=';
  }
  return text;
}

template <typename T>
void append(std::vector<std::uint8_t>& bytes, const std::vector<T>& values) {
  const std::size_t offset = bytes.size();
  bytes.resize(offset + values.size() * sizeof(T));
  std::memcpy(bytes.data() + offset, values.data(), values.size() * sizeof(T));
}

// The buffer of the document's triangle as a data URI: positions (36 bytes), normals (36 bytes),
// the three indices (6 bytes), padding to 80 bytes.
std::string triangle_buffer_uri(const std::vector<std::uint16_t>& indices) {
  std::vector<std::uint8_t> bytes;
  append<float>(bytes, {0, 0, 0, 1, 0, 0, 0, 0, -1});
  append<float>(bytes, {0, 1, 0, 0, 1, 0, 0, 1, 0});
  append<std::uint16_t>(bytes, indices);
  bytes.resize(80, 0);
  return "data:application/octet-stream;base64," + base64(bytes);
}

// One triangle (counter-clockwise seen from +y) at node 0, a camera at node 1, a quad light facing
// down at node 2.
json valid_document() {
  return {
      {"asset", {{"version", "2.0"}}},
      {"extensionsUsed", {"SHCLIP_polygon_light"}},
      {"scene", 0},
      {"scenes", {{{"nodes", {0, 1, 2}}}}},
      {"nodes",
       {{{"name", "triangle"}, {"mesh", 0}},
        {{"name", "eye"}, {"camera", 0}, {"translation", {0.0, 1.0, 5.0}}},
        {{"name", "lamp"},
         {"translation", {0.0, 2.0, 0.0}},
         {"extensions",
          {{"SHCLIP_polygon_light",
            {{"vertices", {{-0.5, 0.0, -0.5}, {0.5, 0.0, -0.5}, {0.5, 0.0, 0.5}, {-0.5, 0.0, 0.5}}},
             {"radiance", {1.0, 2.0, 3.0}}}}}}}}},
      {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}}}, {"indices", 2}, {"material", 0}}}}}}},
      {"materials",
       {{{"name", "grey"},
         {"pbrMetallicRoughness", {{"baseColorFactor", {0.5, 0.5, 0.5, 1.0}}, {"metallicFactor", 0.0}, {"roughnessFactor", 0.5}}}}}},
      {"cameras", {{{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}}}}}},
      {"accessors",
       {{{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}, {"min", {0, 0, -1}}, {"max", {1, 0, 0}}},
        {{"bufferView", 1}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}},
        {{"bufferView", 2}, {"componentType", 5123}, {"count", 3}, {"type", "SCALAR"}}}},
      {"bufferViews",
       {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 36}},
        {{"buffer", 0}, {"byteOffset", 36}, {"byteLength", 36}},
        {{"buffer", 0}, {"byteOffset", 72}, {"byteLength", 6}}}},
      {"buffers", {{{"byteLength", 80}, {"uri", triangle_buffer_uri({0, 1, 2})}}}},
  };
}

LoadedScene load(const json& document) { return load_gltf_scene_from_memory(document.dump(), "test.gltf"); }

// Loads a document that must be rejected; returns the SceneError's JSON path and message.
struct Rejection {
  std::string json_path;
  std::string message;
};

Rejection rejection_of(const std::string& text) {
  try {
    load_gltf_scene_from_memory(text, "test.gltf");
  } catch (const SceneError& error) {
    EXPECT_EQ(error.file(), "test.gltf");
    return {error.json_path(), error.what()};
  }
  ADD_FAILURE() << "the document was accepted";
  return {};
}

Rejection rejection_of(const std::function<void(json&)>& break_it) {
  json document = valid_document();
  break_it(document);
  return rejection_of(document.dump());
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The document broken by break_it is rejected at json_path with a message containing message_part.
void expect_rejected(const std::function<void(json&)>& break_it, const std::string& json_path,
                     const std::string& message_part) {
  const Rejection rejected = rejection_of(break_it);
  EXPECT_EQ(rejected.json_path, json_path);
  EXPECT_TRUE(contains(rejected.message, message_part)) << rejected.message;
}

const std::string kLightPath = "nodes[2].extensions.SHCLIP_polygon_light";

bool any_warning_contains(const LoadedScene& loaded, const std::string& part) {
  return std::any_of(loaded.warnings.begin(), loaded.warnings.end(),
                     [&](const std::string& warning) { return contains(warning, part); });
}

json& light_of(json& document) { return document["nodes"][2]["extensions"]["SHCLIP_polygon_light"]; }

// ---- The valid document --------------------------------------------------------------------------

TEST(GltfSceneLoader, LoadsTheSmallDocumentWithoutWarnings) {
  const LoadedScene loaded = load(valid_document());
  EXPECT_TRUE(loaded.warnings.empty()) << loaded.warnings.front();
  const Scene& scene = loaded.scene;
  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_EQ(scene.meshes[0].triangles.size(), 1u);
  EXPECT_EQ(scene.meshes[0].positions[1], glm::vec3(1, 0, 0));
  ASSERT_EQ(scene.materials.size(), 1u);
  EXPECT_FLOAT_EQ(scene.materials[0].ggx_alpha, 0.25f);
  ASSERT_EQ(scene.lights.size(), 1u);
  EXPECT_EQ(scene.lights[0].name, "lamp");
  EXPECT_EQ(scene.lights[0].vertices[0], dvec3(-0.5, 2.0, -0.5));  // translated by the node
  EXPECT_NEAR(scene.lights[0].front_normal.y, -1.0, 1e-15);          // counter-clockwise from below
  EXPECT_FALSE(scene.lights[0].two_sided);
  EXPECT_EQ(scene.camera.position(), dvec3(0, 1, 5));
  EXPECT_DOUBLE_EQ(scene.camera.vertical_field_of_view, 0.8);
  EXPECT_TRUE(scene.camera.has_infinite_far_plane());
}

TEST(GltfSceneLoader, AppliesNodeHierarchiesAndMirroringKeepsFrontFaces) {
  json document = valid_document();
  // The light becomes a child of a parent that mirrors x and lifts by 1.
  document["nodes"].push_back({{"children", {2}}, {"scale", {-1.0, 1.0, 1.0}}, {"translation", {0.0, 1.0, 0.0}}});
  document["nodes"][0]["scale"] = {-1.0, 1.0, 1.0};  // mirror the triangle too
  document["scenes"][0]["nodes"] = {0, 1, 3};
  const Scene scene = load(document).scene;
  const PolygonLight& light = scene.lights.at(0);
  EXPECT_NEAR(light.centroid.y, 3.0, 1e-15);
  // The mirror image of a face seen from below is still seen from below (glTF's winding rule).
  EXPECT_NEAR(light.front_normal.y, -1.0, 1e-15);
  const TriangleMesh& mesh = scene.meshes.at(0);
  const glm::uvec3 t = mesh.triangles[0];
  const glm::vec3 face = glm::cross(mesh.positions[t.y] - mesh.positions[t.x], mesh.positions[t.z] - mesh.positions[t.x]);
  EXPECT_GT(face.y, 0.0f);  // still counter-clockwise from +y, like its normals
  EXPECT_GT(mesh.normals[0].y, 0.0f);
  EXPECT_EQ(mesh.positions[1], glm::vec3(-1, 0, 0));
}

TEST(GltfSceneLoader, ComputesFlatNormalsWhenTheFileHasNone) {
  json document = valid_document();
  document["meshes"][0]["primitives"][0]["attributes"].erase("NORMAL");
  const TriangleMesh mesh = load(document).scene.meshes.at(0);
  ASSERT_EQ(mesh.normals.size(), 3u);
  for (const glm::vec3& normal : mesh.normals) EXPECT_EQ(normal, glm::vec3(0, 1, 0));
}

TEST(GltfSceneLoader, ReadsThePhongExponentExtraAndMapsItOtherwise) {
  json document = valid_document();
  document["materials"][0]["extras"] = {{"shclipPhongExponent", 42.0}};
  const Material given = load(document).scene.materials.at(0);
  EXPECT_FLOAT_EQ(given.phong_exponent, 42.0f);
  EXPECT_TRUE(given.phong_exponent_from_file);
  const Material mapped = load(valid_document()).scene.materials.at(0);
  EXPECT_FLOAT_EQ(mapped.phong_exponent, default_phong_exponent(mapped.ggx_alpha));
}

TEST(GltfSceneLoader, PrimitivesWithoutAMaterialGetTheGltfDefault) {
  json document = valid_document();
  document["meshes"][0]["primitives"][0].erase("material");
  const Scene scene = load(document).scene;
  ASSERT_EQ(scene.materials.size(), 2u);
  const Material& fallback = scene.materials[static_cast<std::size_t>(scene.meshes[0].material_index)];
  EXPECT_EQ(scene.meshes[0].material_index, 1);
  EXPECT_FLOAT_EQ(fallback.metallic, 1.0f);
  EXPECT_FLOAT_EQ(fallback.roughness, 1.0f);
}

TEST(GltfSceneLoader, UsesTheFirstPerspectiveCameraInDepthFirstOrder) {
  json document = valid_document();
  document["cameras"].push_back({{"type", "perspective"}, {"perspective", {{"yfov", 0.5}, {"znear", 0.1}}}});
  document["cameras"].push_back({{"type", "orthographic"}, {"orthographic", {{"xmag", 1}, {"ymag", 1}, {"zfar", 10}, {"znear", 0.1}}}});
  // Node 3 (orthographic) has child node 4 (camera 1); both come before node 1 in the scene.
  document["nodes"].push_back({{"camera", 2}, {"children", {4}}});
  document["nodes"].push_back({{"camera", 1}, {"translation", {7.0, 0.0, 0.0}}});
  document["scenes"][0]["nodes"] = {0, 3, 1, 2};
  const LoadedScene loaded = load(document);
  EXPECT_DOUBLE_EQ(loaded.scene.camera.vertical_field_of_view, 0.5);
  EXPECT_EQ(loaded.scene.camera.position(), dvec3(7, 0, 0));
  EXPECT_TRUE(any_warning_contains(loaded, "nodes[3].camera: camera 2 is \"orthographic\""));
  EXPECT_TRUE(any_warning_contains(loaded, "nodes[1].camera: another perspective camera"));
}

// ---- Warnings ------------------------------------------------------------------------------------

TEST(GltfSceneLoader, WarnsAboutUnknownExtensionsAndFieldsAndGoesOn) {
  json document = valid_document();
  document["extensionsUsed"].push_back("KHR_materials_clearcoat");
  document["materials"][0]["extensions"] = {{"KHR_materials_clearcoat", {{"clearcoatFactor", 1.0}}}};
  light_of(document)["colour"] = "red";
  document["materials"][0]["extras"] = {{"shclipPhongExponnent", 10.0}};  // misspelt
  const LoadedScene loaded = load(document);
  EXPECT_EQ(loaded.scene.lights.size(), 1u);
  EXPECT_TRUE(any_warning_contains(loaded, "test.gltf: extensionsUsed[1]: extension \"KHR_materials_clearcoat\" is not supported"));
  EXPECT_TRUE(any_warning_contains(loaded, "nodes[2].extensions.SHCLIP_polygon_light.colour: unknown field"));
  EXPECT_TRUE(any_warning_contains(loaded, "materials[0].extras.shclipPhongExponnent: unknown shclip field"));
  // One warning per unknown extension, not one per use.
  EXPECT_EQ(std::count_if(loaded.warnings.begin(), loaded.warnings.end(),
                          [](const std::string& w) { return contains(w, "KHR_materials_clearcoat"); }),
            1);
}

TEST(GltfSceneLoader, WarnsThatTexturesAndEmissionAreIgnored) {
  json document = valid_document();
  document["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 0}};
  document["materials"][0]["emissiveFactor"] = {1.0, 1.0, 1.0};
  document["textures"] = {{{"source", 0}}};
  document["images"] = {{{"uri", "missing.png"}}};
  const LoadedScene loaded = load(document);
  EXPECT_TRUE(any_warning_contains(loaded, "materials[0].pbrMetallicRoughness.baseColorTexture: textures are not supported"));
  EXPECT_TRUE(any_warning_contains(loaded, "materials[0].emissiveFactor: emissive surfaces are not lights"));
  EXPECT_TRUE(any_warning_contains(loaded, "test.gltf: File not found : missing.png"));  // tinygltf's own
}

TEST(GltfSceneLoader, WarnsAboutPunctualLightsAndAnUnlistedLightExtension) {
  json document = valid_document();
  document["extensionsUsed"] = {"KHR_lights_punctual"};
  document["extensions"] = {{"KHR_lights_punctual", {{"lights", {{{"type", "point"}}}}}}};
  const LoadedScene loaded = load(document);
  EXPECT_EQ(loaded.scene.lights.size(), 1u);  // the polygon light still counts
  EXPECT_TRUE(any_warning_contains(loaded, "extensions.KHR_lights_punctual.lights[0]: punctual lights are ignored"));
  EXPECT_TRUE(any_warning_contains(loaded, "nodes[2].extensions.SHCLIP_polygon_light: the extension is used but not listed"));
}

TEST(GltfSceneLoader, WarnsAboutNonTrianglePrimitivesAndSkipsThem) {
  json document = valid_document();
  document["meshes"][0]["primitives"][0]["mode"] = 1;  // LINES
  const LoadedScene loaded = load(document);
  EXPECT_TRUE(loaded.scene.meshes.empty());
  EXPECT_TRUE(any_warning_contains(loaded, "meshes[0].primitives[0].mode: 1 is not TRIANGLES"));
}

// ---- Rejections ----------------------------------------------------------------------------------

TEST(GltfSceneLoader, RejectsAMissingFile) {
  try {
    load_gltf_scene("/nonexistent/shclip/scene.gltf");
    FAIL() << "accepted a missing file";
  } catch (const SceneError& error) {
    EXPECT_EQ(error.file(), "/nonexistent/shclip/scene.gltf");
    EXPECT_TRUE(contains(error.what(), "no such file"));
  }
}

TEST(GltfSceneLoader, RejectsADirectory) {
  const std::string folder = std::filesystem::temp_directory_path().string();
  try {
    load_gltf_scene(folder);
    FAIL() << "accepted a directory";
  } catch (const SceneError& error) {
    EXPECT_TRUE(contains(error.what(), "is a directory"));
  }
}

TEST(GltfSceneLoader, RejectsTextThatIsNotJson) {
  EXPECT_TRUE(contains(rejection_of("this is not { json").message, "not a usable glTF 2.0 file"));
}

TEST(GltfSceneLoader, RejectsJsonThatIsNotGltf) {
  EXPECT_TRUE(contains(rejection_of(R"({"hello": "world"})").message, "not a usable glTF 2.0 file"));
  expect_rejected([](json& d) { d["asset"]["version"] = "1.0"; }, "asset.version", "is not a glTF 2.x version");
}

TEST(GltfSceneLoader, RejectsARequiredExtensionItDoesNotSupport) {
  expect_rejected(
      [](json& d) {
        d["extensionsUsed"].push_back("KHR_draco_mesh_compression");
        d["extensionsRequired"] = {"KHR_draco_mesh_compression"};
      },
      "extensionsRequired[0]", "\"KHR_draco_mesh_compression\" is not supported");
  // Requiring the light extension itself is fine.
  json document = valid_document();
  document["extensionsRequired"] = {"SHCLIP_polygon_light"};
  EXPECT_EQ(load(document).scene.lights.size(), 1u);
}

TEST(GltfSceneLoader, RejectsLightsWithTooFewOrTooManyVertices) {
  expect_rejected([](json& d) { light_of(d)["vertices"] = {{0, 0, 0}, {1, 0, 0}}; }, kLightPath + ".vertices",
                  "2 vertices (a light needs 3 to 8)");
  expect_rejected(
      [](json& d) {
        json vertices = json::array();
        for (int i = 0; i < 9; ++i) vertices.push_back({std::cos(0.7 * i), 0.0, std::sin(0.7 * i)});
        light_of(d)["vertices"] = vertices;
      },
      kLightPath + ".vertices", "9 vertices");
}

TEST(GltfSceneLoader, RejectsANonPlanarLight) {
  expect_rejected([](json& d) { light_of(d)["vertices"][2] = {0.5, 0.3, 0.5}; }, kLightPath + ".vertices", "not planar");
}

TEST(GltfSceneLoader, RejectsANonFiniteLightVertex) {
  // JSON has no infinity or NaN, and the parser refuses a literal that overflows.
  std::string text = valid_document().dump();
  const std::string vertex = "[0.5,0.0,-0.5]";
  ASSERT_NE(text.find(vertex), std::string::npos);
  text.replace(text.find(vertex), vertex.size(), "[1e999,0.0,-0.5]");
  EXPECT_TRUE(contains(rejection_of(text).message, "not a usable glTF 2.0 file"));
  expect_rejected([](json& d) { light_of(d)["vertices"][1] = {"NaN", 0.0, 0.0}; }, kLightPath + ".vertices[1][0]",
                  "must be a number");
  // Finite vertices that the node's world transform sends to infinity.
  expect_rejected(
      [](json& d) {
        d["nodes"][2]["scale"] = {1e308, 1.0, 1.0};
        d["nodes"][2]["translation"] = {1.7e308, 0.0, 0.0};
      },
      kLightPath + ".vertices", "vertex 1 is not finite");
}

TEST(GltfSceneLoader, RejectsASelfIntersectingLight) {
  expect_rejected([](json& d) { light_of(d)["vertices"] = {{0.0, 0.0, 0.0}, {3.0, 0.0, 0.0}, {0.0, 0.0, 1.0}, {1.0, 0.0, 1.0}}; },
                  kLightPath + ".vertices", "self-intersecting");
}

TEST(GltfSceneLoader, RejectsAZeroAreaLight) {
  expect_rejected([](json& d) { light_of(d)["vertices"] = {{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {2.0, 0.0, 0.0}}; },
                  kLightPath + ".vertices", "zero area");
  // A node matrix that sends the light's plane onto a line (x' = x + 2 z): distinct collinear corners.
  expect_rejected(
      [](json& d) {
        d["nodes"][2].erase("translation");
        d["nodes"][2]["matrix"] = {1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, 0.0, 2.0, 0.0, 1.0};
      },
      kLightPath + ".vertices", "zero area");
}

TEST(GltfSceneLoader, RejectsNegativeOrMalformedRadiance) {
  expect_rejected([](json& d) { light_of(d)["radiance"] = {1.0, -0.1, 1.0}; }, kLightPath + ".radiance", "must be >= 0");
  expect_rejected([](json& d) { light_of(d)["radiance"] = {1.0, 1.0}; }, kLightPath + ".radiance", "array of 3 numbers");
  expect_rejected([](json& d) { light_of(d).erase("radiance"); }, kLightPath, "has no \"radiance\"");
  expect_rejected([](json& d) { light_of(d).erase("vertices"); }, kLightPath, "has no \"vertices\"");
  expect_rejected([](json& d) { light_of(d)["twoSided"] = 1; }, kLightPath + ".twoSided", "must be true or false");
}

TEST(GltfSceneLoader, RejectsAMeshWithoutPositions) {
  expect_rejected([](json& d) { d["meshes"][0]["primitives"][0]["attributes"].erase("POSITION"); },
                  "meshes[0].primitives[0].attributes", "no POSITION");
}

TEST(GltfSceneLoader, RejectsASceneWithoutACamera) {
  expect_rejected([](json& d) { d["nodes"][1].erase("camera"); }, "scenes[0]", "no perspective camera");
}

TEST(GltfSceneLoader, RejectsIndicesOutOfRange) {
  expect_rejected([](json& d) { d["nodes"][0]["mesh"] = 5; }, "nodes[0].mesh", "index 5 is out of range (1 meshes)");
  expect_rejected([](json& d) { d["scenes"][0]["nodes"].push_back(9); }, "scenes[0].nodes[3]", "index 9 is out of range");
  expect_rejected([](json& d) { d["nodes"][0]["children"] = {6}; }, "nodes[0].children[0]", "index 6 is out of range (3 nodes)");
  expect_rejected([](json& d) { d["meshes"][0]["primitives"][0]["material"] = 3; }, "meshes[0].primitives[0].material",
                  "index 3 is out of range (1 materials)");
  expect_rejected([](json& d) { d["nodes"][1]["camera"] = 2; }, "nodes[1].camera", "index 2 is out of range (1 cameras)");
  expect_rejected([](json& d) { d["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = 7; },
                  "meshes[0].primitives[0].attributes.NORMAL", "index 7 is out of range (3 accessors)");
  expect_rejected([](json& d) { d["accessors"][0]["bufferView"] = 4; }, "accessors[0].bufferView",
                  "index 4 is out of range (3 bufferViews)");
  expect_rejected([](json& d) { d["bufferViews"][0]["buffer"] = 1; }, "bufferViews[0].buffer",
                  "index 1 is out of range (1 buffers)");
  // An index value past the vertex count, in the index buffer itself.
  expect_rejected([](json& d) { d["buffers"][0]["uri"] = triangle_buffer_uri({0, 1, 3}); }, "accessors[2]",
                  "index 3 (element 2) is out of range (the primitive has 3 vertices)");
  // An accessor reaching past its buffer view, a view past its buffer.
  expect_rejected([](json& d) { d["accessors"][0]["count"] = 4; }, "accessors[0]", "extend past the end of bufferView 0");
  expect_rejected([](json& d) { d["bufferViews"][1]["byteLength"] = 60; }, "bufferViews[1]",
                  "extends past the end of buffer 0 (80 bytes)");
}

TEST(GltfSceneLoader, RejectsANodeReachedTwice) {
  expect_rejected([](json& d) { d["nodes"][0]["children"] = {0}; }, "nodes[0].children[0]", "reached twice");
}

TEST(GltfSceneLoader, RejectsBadMaterialsAndCameras) {
  expect_rejected([](json& d) { d["materials"][0]["pbrMetallicRoughness"]["roughnessFactor"] = 1.5; }, "materials[0]",
                  "roughnessFactor");
  expect_rejected([](json& d) { d["materials"][0]["extras"] = {{"shclipPhongExponent", "high"}}; },
                  "materials[0].extras.shclipPhongExponent", "must be a number");
  expect_rejected([](json& d) { d["cameras"][0]["perspective"]["yfov"] = 3.5; }, "cameras[0].perspective", "yfov");
}

// ---- The asset scenes ----------------------------------------------------------------------------

TEST(GltfSceneLoader, RoomSpheres) {
  const LoadedScene loaded = load_gltf_scene(kScenes + "/room_spheres.gltf");
  EXPECT_TRUE(loaded.warnings.empty()) << loaded.warnings.front();
  const Scene& scene = loaded.scene;
  ASSERT_EQ(scene.meshes.size(), 7u);  // floor, back wall, 5 spheres
  EXPECT_EQ(scene.triangle_count(), 2 + 2 + 5 * kSphereTriangles);
  ASSERT_EQ(scene.materials.size(), 7u);
  // The five spheres, left to right, from rough to glossy; the last two metallic.
  for (int i = 0; i < 5; ++i) {
    const TriangleMesh& sphere = scene.meshes[static_cast<std::size_t>(2 + i)];
    EXPECT_EQ(sphere.positions.size(), kSphereVertices);
    const Material& material = scene.materials[static_cast<std::size_t>(sphere.material_index)];
    EXPECT_NEAR(material.roughness, 0.9f - 0.2f * static_cast<float>(i), 1e-6f);
    EXPECT_EQ(material.metallic, i >= 3 ? 1.0f : 0.0f);
    const glm::vec3 centre(-2.0f + static_cast<float>(i), 0.45f, -1.0f);
    for (std::size_t v = 0; v < sphere.positions.size(); v += 37) {
      EXPECT_NEAR(glm::length(sphere.positions[v] - centre), 0.45f, 1e-6f);
      EXPECT_NEAR(glm::dot(sphere.normals[v], glm::normalize(sphere.positions[v] - centre)), 1.0f, 1e-5f);
    }
  }
  ASSERT_EQ(scene.lights.size(), 1u);
  const PolygonLight& light = scene.lights[0];
  EXPECT_EQ(light.vertices.size(), 4u);
  EXPECT_NEAR(light.area, 3.0, 1e-12);
  EXPECT_NEAR(light.front_normal.y, -1.0, 1e-12);  // faces down onto the spheres
  EXPECT_NEAR(light.centroid.y, 3.2, 1e-12);
  EXPECT_EQ(light.radiance, dvec3(10.0, 9.5, 9.0));
  EXPECT_NEAR(glm::length(scene.camera.position() - dvec3(0.0, 1.6, 4.0)), 0.0, 1e-12);
  const dvec3 towards_target = glm::normalize(dvec3(0.0, 0.6, -1.0) - scene.camera.position());
  EXPECT_NEAR(glm::dot(scene.camera.forward(), towards_target), 1.0, 1e-10);
}

TEST(GltfSceneLoader, PolygonLights) {
  const LoadedScene loaded = load_gltf_scene(kScenes + "/polygon_lights.gltf");
  EXPECT_TRUE(loaded.warnings.empty()) << loaded.warnings.front();
  const Scene& scene = loaded.scene;
  EXPECT_EQ(scene.meshes.size(), 2u);
  ASSERT_EQ(scene.lights.size(), 7u);
  std::vector<std::size_t> vertex_counts;
  int two_sided = 0;
  for (const PolygonLight& light : scene.lights) {
    vertex_counts.push_back(light.vertices.size());
    two_sided += light.two_sided ? 1 : 0;
  }
  EXPECT_EQ(vertex_counts, (std::vector<std::size_t>{3, 4, 5, 6, 8, 4, 4}));
  EXPECT_EQ(two_sided, 1);
  const auto find = [&](const std::string& name) -> const PolygonLight& {
    const auto it = std::find_if(scene.lights.begin(), scene.lights.end(), [&](const PolygonLight& l) { return l.name == name; });
    EXPECT_NE(it, scene.lights.end()) << name;
    return *it;
  };
  // The L: 1.2 x 0.4 plus 0.4 x 0.8; the pentagon faces down after its node's rotation.
  EXPECT_NEAR(find("concave_l").area, 0.8, 1e-12);
  EXPECT_NEAR(find("pentagon").front_normal.y, -1.0, 1e-5);
  EXPECT_NEAR(find("pentagon").area, 2.5 * 0.25 * std::sin(2 * std::numbers::pi / 5), 1e-5);
  // One light crosses the floor's plane y = 0.
  const PolygonLight& crossing = find("below_horizon_quad");
  const auto [lowest, highest] = std::minmax_element(crossing.vertices.begin(), crossing.vertices.end(),
                                                     [](const dvec3& a, const dvec3& b) { return a.y < b.y; });
  EXPECT_LT(lowest->y, 0.0);
  EXPECT_GT(highest->y, 0.0);
  // The two-sided one lies in a plane through the camera: seen edge-on.
  const PolygonLight& edge_on = find("edge_on_two_sided_quad");
  EXPECT_TRUE(edge_on.two_sided);
  EXPECT_NEAR(glm::dot(edge_on.front_normal, scene.camera.position() - edge_on.centroid), 0.0, 1e-12);
}

TEST(GltfSceneLoader, GlossyPlane) {
  const LoadedScene loaded = load_gltf_scene(kScenes + "/glossy_plane.gltf");
  EXPECT_TRUE(loaded.warnings.empty()) << loaded.warnings.front();
  const Scene& scene = loaded.scene;
  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_EQ(scene.triangle_count(), 2u);
  const Material& plane = scene.materials.at(static_cast<std::size_t>(scene.meshes[0].material_index));
  EXPECT_GE(plane.roughness, 0.2f);
  EXPECT_LE(plane.roughness, 0.3f);
  ASSERT_EQ(scene.lights.size(), 1u);
  const PolygonLight& light = scene.lights[0];
  EXPECT_NEAR(light.area, 1.2 * 0.8, 1e-12);
  // Above the plane, facing down onto it and towards the camera.
  for (const dvec3& v : light.vertices) EXPECT_GT(v.y, 0.0);
  EXPECT_LT(light.front_normal.y, 0.0);
  EXPECT_GT(glm::dot(light.front_normal, scene.camera.position() - light.centroid), 0.0);
}

// ---- Effects: emission profiles, portals, the medium (scene_effects.h) ---------------------------

const std::string kEmissionPath = kLightPath + ".emission";
const std::string kPortalPath = "nodes[3].extensions.SHCLIP_portal";
const std::string kMediumPath = "extensions.SHCLIP_medium";

// An (empty) environment map file for portals, removed at the end of the test.
class EnvironmentFile {
 public:
  explicit EnvironmentFile(const std::string& name)
      : path_(std::filesystem::temp_directory_path() / ("shclip_loader_test_" + std::to_string(::getpid()) + "_" + name)) {
    std::ofstream(path_) << "not read by the loader";
  }
  ~EnvironmentFile() { std::filesystem::remove(path_); }
  std::string path() const { return path_.string(); }

 private:
  std::filesystem::path path_;
};

// The valid document with a portal (a 1 m square window in the plane z = -2, facing +z) at node 3.
json document_with_portal(const std::string& environment) {
  json document = valid_document();
  document["extensionsUsed"].push_back("SHCLIP_portal");
  document["nodes"].push_back(
      {{"name", "window"},
       {"extensions",
        {{"SHCLIP_portal",
          {{"vertices", {{-0.5, 0.5, -2.0}, {0.5, 0.5, -2.0}, {0.5, 1.5, -2.0}, {-0.5, 1.5, -2.0}}},
           {"environment", environment}}}}}});
  document["scenes"][0]["nodes"].push_back(3);
  return document;
}

json medium_extension() {
  return {{"extinction", 0.2}, {"albedo", {0.9, 0.8, 0.7}}, {"phase", {{"type", "henyey-greenstein"}, {"g", 0.5}}}};
}

TEST(GltfSceneLoader, ReadsAZonalEmissionProfile) {
  json document = valid_document();
  light_of(document)["emission"] = {{"zonal", {1.0, 0.8, 0.2}}};
  const LoadedScene loaded = load(document);
  EXPECT_TRUE(loaded.warnings.empty()) << loaded.warnings.front();
  EXPECT_EQ(loaded.scene.lights.at(0).emission_profile, (std::vector<double>{1.0, 0.8, 0.2}));
  EXPECT_TRUE(load(valid_document()).scene.lights.at(0).emission_profile.empty());
}

// (tinygltf drops extension values that are not objects, and empty objects and arrays, before
// the loader sees them: "emission": {} or "zonal": [] read as absent. host/scene/README.md.)
TEST(GltfSceneLoader, RejectsMalformedEmissionProfiles) {
  expect_rejected([](json& d) { light_of(d)["emission"] = {1.0, 0.5}; }, kEmissionPath, "must be an object");
  expect_rejected([](json& d) { light_of(d)["emission"] = {{"zonal", {1.0}}, {"sh", {1.0}}}; }, kEmissionPath + ".sh",
                  "unknown field");
  expect_rejected([](json& d) { light_of(d)["emission"] = {{"zonal", 1.0}}; }, kEmissionPath + ".zonal",
                  "must be an array");
  expect_rejected([](json& d) { light_of(d)["emission"] = {{"zonal", {1.0, "x"}}}; }, kEmissionPath + ".zonal[1]",
                  "must be a number");
  expect_rejected([](json& d) { light_of(d)["emission"] = {{"zonal", std::vector<double>(17, 0.1)}}; },
                  kEmissionPath + ".zonal", "1 to 16");
  expect_rejected([](json& d) { light_of(d)["emission"] = {{"zonal", {0.2, -1.0}}}; }, kEmissionPath + ".zonal",
                  "negative");
  expect_rejected(
      [](json& d) {
        light_of(d)["emission"] = {{"zonal", {1.0, 0.5}}};
        light_of(d)["twoSided"] = true;
      },
      kEmissionPath, "two-sided");
}

TEST(GltfSceneLoader, ReadsAPortalWithItsEnvironmentFile) {
  const EnvironmentFile environment("sky.exr");
  json document = document_with_portal(environment.path());
  document["extensionsRequired"] = {"SHCLIP_portal"};
  const LoadedScene loaded = load(document);
  EXPECT_TRUE(loaded.warnings.empty()) << loaded.warnings.front();
  ASSERT_EQ(loaded.scene.portals.size(), 1u);
  const PolygonPortal& portal = loaded.scene.portals[0];
  EXPECT_EQ(portal.name, "window");
  EXPECT_EQ(portal.environment_path, environment.path());
  EXPECT_EQ(portal.vertices.size(), 4u);
  EXPECT_NEAR(portal.front_normal.z, 1.0, 1e-15);  // counter-clockwise seen from +z
  EXPECT_EQ(loaded.scene.lights.size(), 1u);       // a portal is not a light
}

TEST(GltfSceneLoader, RejectsMalformedPortals) {
  const EnvironmentFile environment("sky.hdr");
  const auto expect_portal_rejected = [&](const std::function<void(json&)>& break_it, const std::string& json_path,
                                          const std::string& message_part) {
    json document = document_with_portal(environment.path());
    break_it(document["nodes"][3]["extensions"]["SHCLIP_portal"]);
    const Rejection rejected = rejection_of(document.dump());
    EXPECT_EQ(rejected.json_path, json_path);
    EXPECT_TRUE(contains(rejected.message, message_part)) << rejected.message;
  };
  expect_portal_rejected([](json& p) { p.erase("vertices"); }, kPortalPath, "has no \"vertices\"");
  expect_portal_rejected([](json& p) { p.erase("environment"); }, kPortalPath, "has no \"environment\"");
  expect_portal_rejected([](json& p) { p["vertices"] = {{0, 0, 0}, {1, 0, 0}}; }, kPortalPath + ".vertices",
                         "portal: 2 vertices");
  expect_portal_rejected([](json& p) { p["vertices"][2] = {0.5, 1.5, -1.0}; }, kPortalPath + ".vertices", "not planar");
  expect_portal_rejected([](json& p) { p["environment"] = 3; }, kPortalPath + ".environment", "EXR or HDR");
  expect_portal_rejected([](json& p) { p["environment"] = ""; }, kPortalPath + ".environment", "EXR or HDR");
  expect_portal_rejected([](json& p) { p["environment"] = "sky.png"; }, kPortalPath + ".environment",
                         "not an .exr or .hdr file");
  expect_portal_rejected([&](json& p) { p["environment"] = environment.path() + ".missing.exr"; },
                         kPortalPath + ".environment", "no such file");
}

TEST(GltfSceneLoader, ReadsTheMedium) {
  json document = valid_document();
  document["extensionsUsed"].push_back("SHCLIP_medium");
  document["extensions"]["SHCLIP_medium"] = medium_extension();
  const LoadedScene loaded = load(document);
  EXPECT_TRUE(loaded.warnings.empty()) << loaded.warnings.front();
  ASSERT_TRUE(loaded.scene.medium.has_value());
  EXPECT_EQ(loaded.scene.medium->extinction, 0.2);
  EXPECT_EQ(loaded.scene.medium->albedo, dvec3(0.9, 0.8, 0.7));
  EXPECT_EQ(loaded.scene.medium->phase, PhaseFunctionKind::henyey_greenstein);
  EXPECT_EQ(loaded.scene.medium->phase_parameter, 0.5);
  EXPECT_FALSE(load(valid_document()).scene.medium.has_value());
}

TEST(GltfSceneLoader, RejectsMalformedMedia) {
  const auto expect_medium_rejected = [](const std::function<void(json&)>& break_it, const std::string& json_path,
                                         const std::string& message_part) {
    expect_rejected(
        [&](json& d) {
          d["extensions"]["SHCLIP_medium"] = medium_extension();
          break_it(d["extensions"]["SHCLIP_medium"]);
        },
        json_path, message_part);
  };
  expect_medium_rejected([](json& m) { m.erase("extinction"); }, kMediumPath, "has no \"extinction\"");
  expect_medium_rejected([](json& m) { m.erase("albedo"); }, kMediumPath, "has no \"albedo\"");
  expect_medium_rejected([](json& m) { m.erase("phase"); }, kMediumPath, "has no \"phase\"");
  expect_medium_rejected([](json& m) { m["extinction"] = "thick"; }, kMediumPath + ".extinction", "must be a number");
  expect_medium_rejected([](json& m) { m["extinction"] = 0.0; }, kMediumPath, "must be finite and > 0");
  expect_medium_rejected([](json& m) { m["albedo"] = {0.5, 0.5}; }, kMediumPath + ".albedo", "array of 3 numbers");
  expect_medium_rejected([](json& m) { m["albedo"] = {0.5, 1.2, 0.5}; }, kMediumPath, "albedo channel 1");
  expect_medium_rejected([](json& m) { m["phase"] = "isotropic"; }, kMediumPath + ".phase", "with a \"type\"");
  expect_medium_rejected([](json& m) { m["phase"] = {{"type", "rayleigh"}}; }, kMediumPath + ".phase.type",
                         "unknown phase function");
  expect_medium_rejected([](json& m) { m["phase"] = {{"type", "henyey-greenstein"}}; }, kMediumPath + ".phase",
                         "has no \"g\"");
  expect_medium_rejected([](json& m) { m["phase"] = {{"type", "schlick"}, {"k", 1.0}}; }, kMediumPath, "k = 1");
  expect_medium_rejected([](json& m) { m["phase"] = {{"type", "schlick"}, {"g", 0.5}}; }, kMediumPath + ".phase.g",
                         "unknown field");
  expect_medium_rejected([](json& m) { m["phase"] = {{"type", "isotropic"}, {"g", 0.5}}; }, kMediumPath + ".phase.g",
                         "unknown field");
}

TEST(GltfSceneLoader, DiffuseQuad) {
  const LoadedScene loaded = load_gltf_scene(kScenes + "/diffuse_quad.gltf");
  EXPECT_TRUE(loaded.warnings.empty()) << loaded.warnings.front();
  const Scene& scene = loaded.scene;
  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_EQ(scene.triangle_count(), 2u);
  const Material& plane = scene.materials.at(static_cast<std::size_t>(scene.meshes[0].material_index));
  EXPECT_EQ(plane.roughness, 1.0f);
  EXPECT_EQ(plane.metallic, 0.0f);
  ASSERT_EQ(scene.lights.size(), 1u);
  EXPECT_NEAR(scene.lights[0].front_normal.y, -1.0, 1e-15);
  EXPECT_TRUE(scene.portals.empty());
  EXPECT_FALSE(scene.medium.has_value());
}

}  // namespace
}  // namespace shclip::host
