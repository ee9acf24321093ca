// Loads a glTF 2.0 file (.gltf with embedded or external buffers, or .glb) into a Scene: every
// triangle primitive of the default scene (or scene 0) in world space, its materials, the polygon
// lights of the SHCLIP_polygon_light node extension, and the first perspective camera met in a
// depth-first walk of the scene's node trees. The file format, the extension and every rule the
// loader applies are in host/scene/README.md.
//
// A file the loader cannot use throws SceneError (a shclip::InvalidInput) naming the file, the
// JSON path and the problem. What it can use but ignores (textures, unknown extensions, extra
// cameras, non-triangle primitives, ...) is reported in LoadedScene::warnings for the caller to
// print; nothing is printed here.
#pragma once

#include <string>
#include <vector>

#include "scene.h"
#include "scene_error.h"

namespace shclip::host {

// The glTF extension that marks polygon lights (host/scene/README.md).
inline constexpr const char* kPolygonLightExtension = "SHCLIP_polygon_light";
// The node extension that marks portals and the file-level one that fills the scene with a
// homogeneous medium (host/scene/README.md, scene_effects.h).
inline constexpr const char* kPortalExtension = "SHCLIP_portal";
inline constexpr const char* kMediumExtension = "SHCLIP_medium";

struct LoadedScene {
  Scene scene;
  std::vector<std::string> warnings;  // each "file: json path: what was ignored and why"
};

LoadedScene load_gltf_scene(const std::string& path);

// The same from text in memory (glTF JSON or GLB bytes); `name` stands for the file in messages
// and base_directory resolves external buffer URIs.
LoadedScene load_gltf_scene_from_memory(const std::string& bytes, const std::string& name,
                                        const std::string& base_directory = "");

}  // namespace shclip::host
