#include "gltf_scene_loader.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>
#include <set>
#include <sstream>
#include <utility>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>
#include <tiny_gltf.h>

namespace shclip::host {
namespace {

// The extensions this loader understands; any other listed in extensionsRequired is an error.
const std::set<std::string> kSupportedExtensions = {kPolygonLightExtension, kPortalExtension, kMediumExtension};
const std::set<std::string> kPolygonLightKeys = {"vertices", "radiance", "twoSided", "emission"};
const std::set<std::string> kPortalKeys = {"vertices", "environment"};
const std::set<std::string> kMediumKeys = {"extinction", "albedo", "phase"};
constexpr const char* kPhongExponentExtra = "shclipPhongExponent";

std::string indexed(const std::string& array_path, std::size_t index) {
  return array_path + "[" + std::to_string(index) + "]";
}

// Ignores images: textures are not used (their presence is a warning), so their data is not
// decoded and a missing image file does not stop the scene from loading.
bool skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int,
                const unsigned char*, int, void*) {
  return true;
}

std::size_t component_size(int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return 4;
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
  }
}

// Where an accessor's elements lie in its buffer, after every bound has been checked.
struct AccessorData {
  const unsigned char* first = nullptr;
  std::size_t stride = 0;
  std::size_t count = 0;
  int component_type = 0;
};

class GltfSceneBuilder {
 public:
  GltfSceneBuilder(const tinygltf::Model& model, std::string file, std::string base_directory)
      : model_(model), file_(std::move(file)), base_directory_(std::move(base_directory)) {}

  LoadedScene build() {
    check_version();
    check_extension_lists();
    read_medium();
    warn_about_unused_features();
    read_materials();
    const int scene_index = select_scene();
    const tinygltf::Scene& gltf_scene = model_.scenes[static_cast<std::size_t>(scene_index)];
    const std::string scene_path = indexed("scenes", static_cast<std::size_t>(scene_index));
    visited_nodes_.assign(model_.nodes.size(), false);
    for (std::size_t i = 0; i < gltf_scene.nodes.size(); ++i) {
      visit_node(gltf_scene.nodes[i], glm::dmat4(1.0), indexed(scene_path + ".nodes", i));
    }
    if (!camera_found_) {
      fail(scene_path, "no perspective camera in the scene (the host renders from the first one "
                       "met in a depth-first walk of the scene's nodes)");
    }
    if (default_material_index_) {
      scene_.materials.push_back(make_metallic_roughness_material("glTF default material", glm::vec3(1.0f),
                                                                  1.0f, 1.0f, false));
    }
    scene_.source = file_;
    return LoadedScene{std::move(scene_), std::move(warnings_)};
  }

 private:
  [[noreturn]] void fail(const std::string& path, const std::string& problem) const {
    throw SceneError(file_, path, problem);
  }

  void warn(const std::string& path, const std::string& message) {
    warnings_.push_back(file_ + ": " + (path.empty() ? "" : path + ": ") + message);
  }

  // Warns once per extension name about an extension this loader does not understand.
  void warn_about_extensions(const tinygltf::ExtensionMap& extensions, const std::string& path) {
    for (const auto& [name, value] : extensions) {
      const bool on_node = path.rfind("nodes[", 0) == 0;
      if ((name == kPolygonLightExtension || name == kPortalExtension) && on_node) continue;
      if (name == kMediumExtension && path.empty()) continue;
      if (warned_extensions_.insert(name).second) {
        warn((path.empty() ? "" : path + ".") + "extensions." + name, "unknown extension, ignored");
      }
    }
  }

  void check_version() {
    const std::string& version = model_.asset.version;
    if (version.empty() || version.substr(0, 2) != "2.") {
      fail("asset.version", "\"" + version + "\" is not a glTF 2.x version");
    }
  }

  void check_extension_lists() {
    for (std::size_t i = 0; i < model_.extensionsRequired.size(); ++i) {
      const std::string& name = model_.extensionsRequired[i];
      if (!kSupportedExtensions.contains(name)) {
        fail(indexed("extensionsRequired", i),
             "required extension \"" + name + "\" is not supported (this loader supports " +
                 kPolygonLightExtension + ", " + kPortalExtension + " and " + kMediumExtension + ")");
      }
    }
    for (std::size_t i = 0; i < model_.extensionsUsed.size(); ++i) {
      const std::string& name = model_.extensionsUsed[i];
      if (!kSupportedExtensions.contains(name) && warned_extensions_.insert(name).second) {
        warn(indexed("extensionsUsed", i), "extension \"" + name + "\" is not supported, ignored");
      }
    }
    warn_about_extensions(model_.extensions, "");
  }

  void warn_about_unused_features() {
    if (!model_.animations.empty()) warn("animations", "animations are ignored (the scene is static)");
    if (!model_.skins.empty()) warn("skins", "skins are ignored (meshes are drawn in their bind pose)");
    for (std::size_t i = 0; i < model_.lights.size(); ++i) {
      warn(indexed("extensions.KHR_lights_punctual.lights", i),
           "punctual lights are ignored (only SHCLIP_polygon_light lights are used)");
    }
  }

  // ---- Materials -------------------------------------------------------------------------------

  void read_materials() {
    for (std::size_t i = 0; i < model_.materials.size(); ++i) {
      const tinygltf::Material& gltf = model_.materials[i];
      const std::string path = indexed("materials", i);
      const tinygltf::PbrMetallicRoughness& pbr = gltf.pbrMetallicRoughness;
      warn_about_texture(gltf.pbrMetallicRoughness.baseColorTexture.index, path + ".pbrMetallicRoughness.baseColorTexture");
      warn_about_texture(pbr.metallicRoughnessTexture.index, path + ".pbrMetallicRoughness.metallicRoughnessTexture");
      warn_about_texture(gltf.normalTexture.index, path + ".normalTexture");
      warn_about_texture(gltf.occlusionTexture.index, path + ".occlusionTexture");
      warn_about_texture(gltf.emissiveTexture.index, path + ".emissiveTexture");
      warn_about_extensions(gltf.extensions, path);
      warn_about_extensions(pbr.extensions, path + ".pbrMetallicRoughness");
      if (gltf.alphaMode != "OPAQUE") {
        warn(path + ".alphaMode", "\"" + gltf.alphaMode + "\" is ignored (every surface is opaque)");
      }
      if (std::any_of(gltf.emissiveFactor.begin(), gltf.emissiveFactor.end(), [](double e) { return e != 0.0; })) {
        warn(path + ".emissiveFactor", "emissive surfaces are not lights here, ignored (mark lights with " +
                                           std::string(kPolygonLightExtension) + ")");
      }
      if (pbr.baseColorFactor.size() != 4) {
        fail(path + ".pbrMetallicRoughness.baseColorFactor",
             std::to_string(pbr.baseColorFactor.size()) + " values (expected 4: RGBA)");
      }
      const glm::vec3 base_color(static_cast<float>(pbr.baseColorFactor[0]), static_cast<float>(pbr.baseColorFactor[1]),
                                 static_cast<float>(pbr.baseColorFactor[2]));
      std::optional<float> phong_exponent;
      if (gltf.extras.IsObject()) {
        for (const std::string& key : gltf.extras.Keys()) {
          if (key == kPhongExponentExtra) {
            const tinygltf::Value& value = gltf.extras.Get(key);
            if (!value.IsNumber()) fail(path + ".extras." + key, "must be a number");
            phong_exponent = static_cast<float>(value.GetNumberAsDouble());
          } else if (key.rfind("shclip", 0) == 0) {
            warn(path + ".extras." + key, "unknown shclip field, ignored (known: " +
                                              std::string(kPhongExponentExtra) + ")");
          }
        }
      }
      try {
        scene_.materials.push_back(make_metallic_roughness_material(
            gltf.name.empty() ? path : gltf.name, base_color, static_cast<float>(pbr.metallicFactor),
            static_cast<float>(pbr.roughnessFactor), gltf.doubleSided, phong_exponent));
      } catch (const InvalidInput& error) {
        fail(path, error.what());
      }
    }
  }

  void warn_about_texture(int texture_index, const std::string& path) {
    if (texture_index >= 0) warn(path, "textures are not supported, ignored (the factors alone are used)");
  }

  // ---- Scene graph -----------------------------------------------------------------------------

  int select_scene() {
    if (model_.scenes.empty()) fail("scenes", "the file has no scene");
    if (model_.defaultScene >= static_cast<int>(model_.scenes.size())) {
      fail("scene", "index " + std::to_string(model_.defaultScene) + " is out of range (" +
                        std::to_string(model_.scenes.size()) + " scenes)");
    }
    const int index = std::max(model_.defaultScene, 0);
    warn_about_extensions(model_.scenes[static_cast<std::size_t>(index)].extensions, indexed("scenes", static_cast<std::size_t>(index)));
    return index;
  }

  std::size_t checked_index(int index, std::size_t size, const std::string& path, const char* what) const {
    if (index < 0 || static_cast<std::size_t>(index) >= size) {
      fail(path, "index " + std::to_string(index) + " is out of range (" + std::to_string(size) + " " + what + ")");
    }
    return static_cast<std::size_t>(index);
  }

  glm::dmat4 local_transform(const tinygltf::Node& node, const std::string& path) const {
    if (!node.matrix.empty()) {
      if (node.matrix.size() != 16) fail(path + ".matrix", std::to_string(node.matrix.size()) + " values (expected 16)");
      return glm::make_mat4(node.matrix.data());  // both column-major
    }
    const auto check_size = [&](const std::vector<double>& values, std::size_t expected, const char* name) {
      if (!values.empty() && values.size() != expected) {
        fail(path + "." + name, std::to_string(values.size()) + " values (expected " + std::to_string(expected) + ")");
      }
    };
    check_size(node.translation, 3, "translation");
    check_size(node.rotation, 4, "rotation");
    check_size(node.scale, 3, "scale");
    glm::dmat4 transform(1.0);
    if (!node.translation.empty()) transform[3] = glm::dvec4(node.translation[0], node.translation[1], node.translation[2], 1.0);
    if (!node.rotation.empty()) {
      // glTF stores the unit quaternion as [x, y, z, w]; glm's constructor takes (w, x, y, z).
      const glm::dquat rotation(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
      const double length = glm::length(rotation);
      if (!(std::abs(length - 1.0) < 1e-3)) fail(path + ".rotation", "is not a unit quaternion");
      transform = transform * glm::mat4_cast(rotation / length);
    }
    if (!node.scale.empty()) {
      transform = transform * glm::dmat4(glm::dvec4(node.scale[0], 0, 0, 0), glm::dvec4(0, node.scale[1], 0, 0),
                                         glm::dvec4(0, 0, node.scale[2], 0), glm::dvec4(0, 0, 0, 1));
    }
    return transform;
  }

  void visit_node(int node_reference, const glm::dmat4& parent_to_world, const std::string& reference_path) {
    const std::size_t node_index = checked_index(node_reference, model_.nodes.size(), reference_path, "nodes");
    const std::string path = indexed("nodes", node_index);
    if (visited_nodes_[node_index]) {
      fail(reference_path, "node " + std::to_string(node_index) +
                               " is reached twice (the node hierarchy must be a set of disjoint trees)");
    }
    visited_nodes_[node_index] = true;
    const tinygltf::Node& node = model_.nodes[node_index];
    const glm::dmat4 node_to_world = parent_to_world * local_transform(node, path);
    warn_about_extensions(node.extensions, path);
    if (node.mesh != -1) {
      const std::size_t mesh_index = checked_index(node.mesh, model_.meshes.size(), path + ".mesh", "meshes");
      add_mesh(mesh_index, node_to_world);
    }
    if (node.camera != -1) {
      const std::size_t camera_index = checked_index(node.camera, model_.cameras.size(), path + ".camera", "cameras");
      add_camera(camera_index, node_to_world, path);
    }
    const auto light = node.extensions.find(kPolygonLightExtension);
    if (light != node.extensions.end()) {
      add_light(light->second, node_to_world, node.name.empty() ? path : node.name,
                path + ".extensions." + kPolygonLightExtension);
    }
    const auto portal = node.extensions.find(kPortalExtension);
    if (portal != node.extensions.end()) {
      add_portal(portal->second, node_to_world, node.name.empty() ? path : node.name,
                 path + ".extensions." + kPortalExtension);
    }
    for (std::size_t i = 0; i < node.children.size(); ++i) {
      visit_node(node.children[i], node_to_world, indexed(path + ".children", i));
    }
  }

  // ---- Cameras ---------------------------------------------------------------------------------

  void add_camera(std::size_t camera_index, const glm::dmat4& node_to_world, const std::string& node_path) {
    const tinygltf::Camera& gltf = model_.cameras[camera_index];
    const std::string path = indexed("cameras", camera_index);
    warn_about_extensions(gltf.extensions, path);
    if (gltf.type != "perspective") {
      warn(node_path + ".camera", "camera " + std::to_string(camera_index) + " is \"" + gltf.type +
                                      "\", not perspective: skipped");
      return;
    }
    if (camera_found_) {
      warn(node_path + ".camera", "another perspective camera, ignored (the first one, at " + camera_node_path_ +
                                      ", is used)");
      return;
    }
    try {
      scene_.camera = make_perspective_camera(gltf.name.empty() ? path : gltf.name, node_to_world,
                                              gltf.perspective.yfov, gltf.perspective.znear, gltf.perspective.zfar);
    } catch (const InvalidInput& error) {
      fail(path + ".perspective", error.what());
    }
    camera_found_ = true;
    camera_node_path_ = node_path;
  }

  // ---- Lights ----------------------------------------------------------------------------------

  double read_number(const tinygltf::Value& value, const std::string& path) const {
    if (!value.IsNumber()) fail(path, "must be a number");
    const double number = value.GetNumberAsDouble();
    if (!std::isfinite(number)) fail(path, "is not finite");
    return number;
  }

  glm::dvec3 read_number_triple(const tinygltf::Value& value, const std::string& path) const {
    if (!value.IsArray() || value.ArrayLen() != 3) fail(path, "must be an array of 3 numbers");
    glm::dvec3 result;
    for (int i = 0; i < 3; ++i) {
      result[i] = read_number(value.Get(i), indexed(path, static_cast<std::size_t>(i)));
    }
    return result;
  }

  // The "vertices" of a light or portal in world space, the winding reversed under a mirroring
  // transform.
  std::vector<glm::dvec3> read_world_polygon(const tinygltf::Value& vertex_list, const glm::dmat4& node_to_world,
                                             const std::string& vertices_path) const {
    if (!vertex_list.IsArray()) fail(vertices_path, "must be an array of [x, y, z] points");
    const std::size_t count = vertex_list.ArrayLen();
    std::vector<glm::dvec3> vertices(count);
    for (std::size_t i = 0; i < count; ++i) {
      const glm::dvec3 local = read_number_triple(vertex_list.Get(static_cast<int>(i)), indexed(vertices_path, i));
      vertices[i] = glm::dvec3(node_to_world * glm::dvec4(local, 1.0));
    }
    // glTF: a transform with a negative determinant turns the winding around, so the polygon's
    // front stays the mirror image of its front (as for the faces of a mesh).
    if (glm::determinant(glm::dmat3(node_to_world)) < 0.0) std::reverse(vertices.begin(), vertices.end());
    return vertices;
  }

  // SHCLIP_polygon_light.emission: {"zonal": [a_0, a_1, ...]} (scene_effects.h).
  std::vector<double> read_emission_profile(const tinygltf::Value& emission, const std::string& path,
                                            bool two_sided) const {
    if (!emission.IsObject()) fail(path, "must be an object such as {\"zonal\": [1.0, 0.5]}");
    for (const std::string& key : emission.Keys())
      if (key != "zonal") fail(path + "." + key, "unknown field (an emission profile has only \"zonal\")");
    // (An empty object never gets here: tinygltf drops empty objects and arrays.)
    if (two_sided) fail(path, "a two-sided light cannot have an emission profile (it is defined about the front normal)");
    const tinygltf::Value& list = emission.Get("zonal");
    const std::string list_path = path + ".zonal";
    if (!list.IsArray()) fail(list_path, "must be an array of Legendre coefficients");
    std::vector<double> coefficients(list.ArrayLen());
    for (std::size_t l = 0; l < coefficients.size(); ++l)
      coefficients[l] = read_number(list.Get(static_cast<int>(l)), indexed(list_path, l));
    try {
      check_zonal_emission_profile(coefficients);
    } catch (const InvalidInput& error) {
      fail(list_path, error.what());
    }
    return coefficients;
  }

  // ---- Portals and the medium ------------------------------------------------------------------

  void add_portal(const tinygltf::Value& extension, const glm::dmat4& node_to_world, const std::string& name,
                  const std::string& path) {
    if (!extension.IsObject()) fail(path, "must be an object");
    for (const std::string& key : extension.Keys())
      if (!kPortalKeys.contains(key)) warn(path + "." + key, "unknown field, ignored");
    if (!extension.Has("vertices")) fail(path, "has no \"vertices\"");
    if (!extension.Has("environment")) fail(path, "has no \"environment\" (the environment map file)");
    const std::string vertices_path = path + ".vertices";
    std::vector<glm::dvec3> vertices = read_world_polygon(extension.Get("vertices"), node_to_world, vertices_path);
    PolygonLight polygon;
    try {  // a portal passes the checks of a light's polygon (polygon_light.h)
      polygon = make_polygon_light(name, std::move(vertices), glm::dvec3(0.0), false);
    } catch (const InvalidInput& error) {
      fail(vertices_path, std::string("portal: ") + error.what());
    }
    const tinygltf::Value& environment = extension.Get("environment");
    const std::string environment_path = path + ".environment";
    if (!environment.IsString() || environment.Get<std::string>().empty())
      fail(environment_path, "must be the name of an EXR or HDR file");
    const std::filesystem::path file = std::filesystem::path(base_directory_) / environment.Get<std::string>();
    const std::string extension_name = file.extension().string();
    if (extension_name != ".exr" && extension_name != ".hdr")
      fail(environment_path, "\"" + environment.Get<std::string>() + "\" is not an .exr or .hdr file");
    std::error_code status_error;
    if (!std::filesystem::is_regular_file(file, status_error))
      fail(environment_path, "no such file: " + file.string());
    scene_.portals.push_back(PolygonPortal{name, polygon.vertices, polygon.front_normal, file.string()});
  }

  // The file-level SHCLIP_medium: {"extinction": s, "albedo": [r, g, b], "phase": {"type": ..., "g"|"k": x}}.
  void read_medium() {
    const auto found = model_.extensions.find(kMediumExtension);
    if (found == model_.extensions.end()) return;
    const tinygltf::Value& medium = found->second;
    const std::string path = std::string("extensions.") + kMediumExtension;
    if (!medium.IsObject()) fail(path, "must be an object");
    for (const std::string& key : medium.Keys())
      if (!kMediumKeys.contains(key)) warn(path + "." + key, "unknown field, ignored");
    for (const char* key : {"extinction", "albedo", "phase"})
      if (!medium.Has(key)) fail(path, std::string("has no \"") + key + "\"");
    const double extinction = read_number(medium.Get("extinction"), path + ".extinction");
    const glm::dvec3 albedo = read_number_triple(medium.Get("albedo"), path + ".albedo");
    const tinygltf::Value& phase = medium.Get("phase");
    const std::string phase_path = path + ".phase";
    if (!phase.IsObject() || !phase.Has("type") || !phase.Get("type").IsString())
      fail(phase_path, "must be an object with a \"type\" (isotropic, henyey-greenstein, schlick)");
    PhaseFunctionKind kind;
    try {
      kind = parse_phase_function_kind(phase.Get("type").Get<std::string>());
    } catch (const InvalidInput& error) {
      fail(phase_path + ".type", error.what());
    }
    const char* parameter_name = kind == PhaseFunctionKind::henyey_greenstein ? "g"
                                 : kind == PhaseFunctionKind::schlick          ? "k"
                                                                               : nullptr;
    for (const std::string& key : phase.Keys())
      if (key != "type" && (!parameter_name || key != parameter_name))
        fail(phase_path + "." + key, "unknown field for the \"" + phase.Get("type").Get<std::string>() + "\" phase function");
    double parameter = 0.0;
    if (parameter_name) {
      if (!phase.Has(parameter_name)) fail(phase_path, std::string("has no \"") + parameter_name + "\"");
      parameter = read_number(phase.Get(parameter_name), phase_path + "." + parameter_name);
    }
    try {
      scene_.medium = make_homogeneous_medium(extinction, albedo, kind, parameter);
    } catch (const InvalidInput& error) {
      fail(path, error.what());
    }
  }

  void add_light(const tinygltf::Value& extension, const glm::dmat4& node_to_world, const std::string& name,
                 const std::string& path) {
    if (!extension.IsObject()) fail(path, "must be an object");
    if (!used_light_extension_ &&
        std::find(model_.extensionsUsed.begin(), model_.extensionsUsed.end(), kPolygonLightExtension) ==
            model_.extensionsUsed.end()) {
      warn(path, std::string("the extension is used but not listed in extensionsUsed"));
    }
    used_light_extension_ = true;
    for (const std::string& key : extension.Keys()) {
      if (!kPolygonLightKeys.contains(key)) warn(path + "." + key, "unknown field, ignored");
    }
    if (!extension.Has("vertices")) fail(path, "has no \"vertices\"");
    if (!extension.Has("radiance")) fail(path, "has no \"radiance\"");
    const std::string vertices_path = path + ".vertices";
    std::vector<glm::dvec3> vertices = read_world_polygon(extension.Get("vertices"), node_to_world, vertices_path);
    const std::string radiance_path = path + ".radiance";
    const glm::dvec3 radiance = read_number_triple(extension.Get("radiance"), radiance_path);
    if (radiance.x < 0.0 || radiance.y < 0.0 || radiance.z < 0.0) fail(radiance_path, "must be >= 0 in every channel");
    bool two_sided = false;
    if (extension.Has("twoSided")) {
      const tinygltf::Value& value = extension.Get("twoSided");
      if (!value.IsBool()) fail(path + ".twoSided", "must be true or false");
      two_sided = value.Get<bool>();
    }
    std::vector<double> emission_profile;
    if (extension.Has("emission")) emission_profile = read_emission_profile(extension.Get("emission"), path + ".emission", two_sided);
    try {
      scene_.lights.push_back(make_polygon_light(name, std::move(vertices), radiance, two_sided));
      scene_.lights.back().emission_profile = std::move(emission_profile);
    } catch (const InvalidInput& error) {
      const bool rotated_or_scaled = glm::dmat3(node_to_world) != glm::dmat3(1.0);
      fail(vertices_path, std::string(error.what()) + (rotated_or_scaled ? " (in world space, after the node's transform)" : ""));
    }
  }

  // ---- Meshes ----------------------------------------------------------------------------------

  AccessorData locate_accessor(int accessor_reference, int expected_type, const std::vector<int>& component_types,
                               const std::string& reference_path) const {
    const std::size_t index = checked_index(accessor_reference, model_.accessors.size(), reference_path, "accessors");
    const tinygltf::Accessor& accessor = model_.accessors[index];
    const std::string path = indexed("accessors", index);
    if (accessor.sparse.isSparse) fail(path, "sparse accessors are not supported");
    if (accessor.type != expected_type) {
      fail(path + ".type", expected_type == TINYGLTF_TYPE_VEC3 ? "must be VEC3" : "must be SCALAR");
    }
    if (std::find(component_types.begin(), component_types.end(), accessor.componentType) == component_types.end()) {
      fail(path + ".componentType", std::to_string(accessor.componentType) + " is not supported here" +
                                        (expected_type == TINYGLTF_TYPE_VEC3 ? " (expected 5126, FLOAT)"
                                                                             : " (expected 5121, 5123 or 5125)"));
    }
    if (accessor.count == 0) fail(path + ".count", "is 0");
    if (accessor.bufferView < 0) fail(path, "has no bufferView (zero-filled accessors are not supported)");
    const std::size_t view_index = checked_index(accessor.bufferView, model_.bufferViews.size(), path + ".bufferView", "bufferViews");
    const tinygltf::BufferView& view = model_.bufferViews[view_index];
    const std::string view_path = indexed("bufferViews", view_index);
    const std::size_t buffer_index = checked_index(view.buffer, model_.buffers.size(), view_path + ".buffer", "buffers");
    const std::size_t buffer_size = model_.buffers[buffer_index].data.size();
    const std::size_t element_size =
        component_size(accessor.componentType) * (expected_type == TINYGLTF_TYPE_VEC3 ? 3 : 1);
    const std::size_t stride = view.byteStride == 0 ? element_size : view.byteStride;
    if (stride < element_size) fail(view_path + ".byteStride", "is smaller than one element");
    if (view.byteOffset > buffer_size || view.byteLength > buffer_size - view.byteOffset) {
      fail(view_path, "extends past the end of buffer " + std::to_string(buffer_index) + " (" +
                          std::to_string(buffer_size) + " bytes)");
    }
    const std::size_t span = accessor.byteOffset + stride * (accessor.count - 1) + element_size;
    if (accessor.count > std::numeric_limits<std::size_t>::max() / stride || span > view.byteLength) {
      fail(path, "its " + std::to_string(accessor.count) + " elements extend past the end of bufferView " +
                     std::to_string(view_index) + " (" + std::to_string(view.byteLength) + " bytes)");
    }
    AccessorData data;
    data.first = model_.buffers[buffer_index].data.data() + view.byteOffset + accessor.byteOffset;
    data.stride = stride;
    data.count = accessor.count;
    data.component_type = accessor.componentType;
    return data;
  }

  std::vector<glm::dvec3> read_vectors(int accessor_reference, const std::string& reference_path) const {
    const AccessorData data = locate_accessor(accessor_reference, TINYGLTF_TYPE_VEC3, {TINYGLTF_COMPONENT_TYPE_FLOAT},
                                              reference_path);
    std::vector<glm::dvec3> vectors(data.count);
    for (std::size_t i = 0; i < data.count; ++i) {
      float components[3];
      std::memcpy(components, data.first + i * data.stride, sizeof components);
      vectors[i] = glm::dvec3(components[0], components[1], components[2]);
      if (!std::isfinite(vectors[i].x) || !std::isfinite(vectors[i].y) || !std::isfinite(vectors[i].z)) {
        fail(indexed("accessors", static_cast<std::size_t>(accessor_reference)),
             "element " + std::to_string(i) + " is not finite");
      }
    }
    return vectors;
  }

  std::vector<std::uint32_t> read_indices(int accessor_reference, const std::string& reference_path) const {
    const AccessorData data = locate_accessor(
        accessor_reference, TINYGLTF_TYPE_SCALAR,
        {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT},
        reference_path);
    std::vector<std::uint32_t> indices(data.count);
    for (std::size_t i = 0; i < data.count; ++i) {
      const unsigned char* element = data.first + i * data.stride;
      if (data.component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) {
        indices[i] = element[0];
      } else if (data.component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
        std::uint16_t value;
        std::memcpy(&value, element, sizeof value);
        indices[i] = value;
      } else {
        std::memcpy(&indices[i], element, sizeof indices[i]);
      }
    }
    return indices;
  }

  void add_mesh(std::size_t mesh_index, const glm::dmat4& node_to_world) {
    const tinygltf::Mesh& mesh = model_.meshes[mesh_index];
    const std::string mesh_path = indexed("meshes", mesh_index);
    warn_about_extensions(mesh.extensions, mesh_path);
    const glm::dmat3 linear(node_to_world);
    const glm::dmat3 normal_transform = glm::inverse(glm::transpose(linear));
    const bool mirrored = glm::determinant(linear) < 0.0;
    for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
      const tinygltf::Primitive& primitive = mesh.primitives[p];
      const std::string path = indexed(mesh_path + ".primitives", p);
      warn_about_extensions(primitive.extensions, path);
      if (primitive.mode != -1 && primitive.mode != TINYGLTF_MODE_TRIANGLES) {
        warn(path + ".mode", std::to_string(primitive.mode) + " is not TRIANGLES (4): primitive skipped");
        continue;
      }
      if (!primitive.targets.empty()) warn(path + ".targets", "morph targets are ignored");
      const auto position_attribute = primitive.attributes.find("POSITION");
      if (position_attribute == primitive.attributes.end()) fail(path + ".attributes", "the primitive has no POSITION");
      std::vector<glm::dvec3> positions = read_vectors(position_attribute->second, path + ".attributes.POSITION");
      std::vector<glm::dvec3> normals;
      const auto normal_attribute = primitive.attributes.find("NORMAL");
      if (normal_attribute != primitive.attributes.end()) {
        normals = read_vectors(normal_attribute->second, path + ".attributes.NORMAL");
        if (normals.size() != positions.size()) {
          fail(path + ".attributes.NORMAL", std::to_string(normals.size()) + " normals for " +
                                                std::to_string(positions.size()) + " positions");
        }
      }
      std::vector<std::uint32_t> indices;
      if (primitive.indices != -1) {
        indices = read_indices(primitive.indices, path + ".indices");
        for (std::size_t i = 0; i < indices.size(); ++i) {
          if (indices[i] >= positions.size()) {
            fail(indexed("accessors", static_cast<std::size_t>(primitive.indices)),
                 "index " + std::to_string(indices[i]) + " (element " + std::to_string(i) +
                     ") is out of range (the primitive has " + std::to_string(positions.size()) + " vertices)");
          }
        }
      } else {
        indices.resize(positions.size());
        for (std::size_t i = 0; i < indices.size(); ++i) indices[i] = static_cast<std::uint32_t>(i);
      }
      if (indices.size() % 3 != 0) {
        fail(primitive.indices >= 0 ? path + ".indices" : path + ".attributes.POSITION",
             std::to_string(indices.size()) + " vertices do not make whole triangles");
      }

      TriangleMesh result;
      result.name = (mesh.name.empty() ? mesh_path : mesh.name) + "/" + std::to_string(p);
      if (primitive.material != -1) {
        result.material_index = static_cast<int>(
            checked_index(primitive.material, model_.materials.size(), path + ".material", "materials"));
      } else {
        if (!default_material_index_) default_material_index_ = static_cast<int>(model_.materials.size());
        result.material_index = *default_material_index_;
      }
      for (glm::dvec3& position : positions) position = glm::dvec3(node_to_world * glm::dvec4(position, 1.0));
      if (normals.empty()) {
        // glTF: without NORMAL, a primitive is flat shaded; give each triangle its own vertices.
        for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
          glm::dvec3 corners[3] = {positions[indices[t]], positions[indices[t + 1]], positions[indices[t + 2]]};
          glm::dvec3 face_normal = glm::cross(corners[1] - corners[0], corners[2] - corners[0]);
          if (mirrored) face_normal = -face_normal;
          const double length = glm::length(face_normal);
          face_normal = length > 0.0 ? face_normal / length : glm::dvec3(0, 0, 1);  // degenerate: never hit
          const auto first = static_cast<std::uint32_t>(result.positions.size());
          for (const glm::dvec3& corner : corners) {
            result.positions.emplace_back(corner);
            result.normals.emplace_back(face_normal);
          }
          result.triangles.emplace_back(first, mirrored ? first + 2 : first + 1, mirrored ? first + 1 : first + 2);
        }
      } else {
        for (std::size_t i = 0; i < positions.size(); ++i) {
          const glm::dvec3 normal = normal_transform * normals[i];
          const double length = glm::length(normal);
          if (!(length > 0.0) || !std::isfinite(length)) {
            fail(indexed("accessors", static_cast<std::size_t>(normal_attribute->second)),
                 "normal " + std::to_string(i) + " is zero or not finite");
          }
          result.positions.emplace_back(positions[i]);
          result.normals.emplace_back(normal / length);
        }
        for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
          // A mirroring transform turns counter-clockwise into clockwise: swap two corners.
          result.triangles.emplace_back(indices[t], mirrored ? indices[t + 2] : indices[t + 1],
                                        mirrored ? indices[t + 1] : indices[t + 2]);
        }
      }
      for (const glm::vec3& position : result.positions) {
        if (!std::isfinite(position.x) || !std::isfinite(position.y) || !std::isfinite(position.z)) {
          fail(path, "a world-space position is not finite (check the node transforms)");
        }
      }
      scene_.meshes.push_back(std::move(result));
    }
  }

  const tinygltf::Model& model_;
  std::string file_;
  std::string base_directory_;
  Scene scene_;
  std::vector<std::string> warnings_;
  std::set<std::string> warned_extensions_;
  std::vector<bool> visited_nodes_;
  std::optional<int> default_material_index_;
  bool camera_found_ = false;
  bool used_light_extension_ = false;
  std::string camera_node_path_;
};

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream stream(text);
  std::string line;
  while (std::getline(stream, line)) {
    if (!line.empty()) lines.push_back(line);
  }
  return lines;
}

}  // namespace

LoadedScene load_gltf_scene_from_memory(const std::string& bytes, const std::string& name,
                                        const std::string& base_directory) {
  tinygltf::TinyGLTF parser;
  parser.SetImageLoader(&skip_image, nullptr);
  tinygltf::Model model;
  std::string error;
  std::string warning;
  const bool is_binary = bytes.size() >= 4 && bytes.compare(0, 4, "glTF") == 0;
  if (bytes.size() > std::numeric_limits<unsigned int>::max()) throw SceneError(name, "", "the file is too large");
  const bool parsed =
      is_binary ? parser.LoadBinaryFromMemory(&model, &error, &warning, reinterpret_cast<const unsigned char*>(bytes.data()),
                                              static_cast<unsigned int>(bytes.size()), base_directory)
                : parser.LoadASCIIFromString(&model, &error, &warning, bytes.data(),
                                             static_cast<unsigned int>(bytes.size()), base_directory);
  if (!parsed) {
    std::string problem = "not a usable glTF 2.0 file";
    for (const std::string& line : split_lines(error)) problem += "; " + line;
    throw SceneError(name, "", problem);
  }
  LoadedScene loaded = GltfSceneBuilder(model, name, base_directory).build();
  std::vector<std::string> parser_warnings;
  for (const std::string& line : split_lines(warning)) parser_warnings.push_back(name + ": " + line);
  loaded.warnings.insert(loaded.warnings.begin(), parser_warnings.begin(), parser_warnings.end());
  return loaded;
}

LoadedScene load_gltf_scene(const std::string& path) {
  std::error_code status_error;
  if (!std::filesystem::exists(path, status_error)) throw SceneError(path, "", "no such file");
  if (std::filesystem::is_directory(path, status_error)) throw SceneError(path, "", "is a directory, not a file");
  std::ifstream file(path, std::ios::binary);
  if (!file) throw SceneError(path, "", "cannot be opened for reading");
  std::string bytes;
  try {
    bytes.assign(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
  } catch (const std::exception& error) {
    throw SceneError(path, "", std::string("cannot be read: ") + error.what());
  }
  if (file.bad()) throw SceneError(path, "", "cannot be read");
  const std::string base_directory = std::filesystem::path(path).parent_path().string();
  return load_gltf_scene_from_memory(bytes, path, base_directory);
}

}  // namespace shclip::host
