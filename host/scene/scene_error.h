// The exception the scene loader throws for a file it cannot use: a shclip::InvalidInput whose
// message names the file, the JSON path of the offending value and the problem, e.g.
//   "room.gltf: nodes[3].extensions.SHCLIP_polygon_light.vertices: 2 vertices (a light needs 3 to 8)".
#pragma once

#include <string>

#include "shclip/errors.h"

namespace shclip::host {

class SceneError : public InvalidInput {
 public:
  // json_path may be empty (the problem concerns the whole file, e.g. it does not exist).
  SceneError(const std::string& file, const std::string& json_path, const std::string& problem)
      : InvalidInput(file + ": " + (json_path.empty() ? "" : json_path + ": ") + problem),
        file_(file),
        json_path_(json_path),
        problem_(problem) {}

  const std::string& file() const { return file_; }
  const std::string& json_path() const { return json_path_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string file_;
  std::string json_path_;
  std::string problem_;
};

}  // namespace shclip::host
