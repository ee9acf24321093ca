// A texture of the demo window's context that shows the renderer's image: each frame the linear
// radiance is tone-mapped on the CPU (host/image/tone_mapping.h, as the PNG files of shclip-render)
// and uploaded as RGB8; Dear ImGui draws it (ImGui::GetBackgroundDrawList()->AddImage) behind the
// panel, so the demo needs no shader of its own.
#pragma once

#include <cstdint>
#include <vector>

namespace shclip::host {

class ImageTexture {
 public:
  ImageTexture() = default;  // the texture is made on the first upload (context current)
  ~ImageTexture();           // the window's context must be current
  ImageTexture(const ImageTexture&) = delete;
  ImageTexture& operator=(const ImageTexture&) = delete;

  // rgb: width x height RGB8 pixels, row 0 at the top (texture coordinate v = 0).
  void upload(const std::vector<std::uint8_t>& rgb, int width, int height);
  // The GL texture name as ImGui's texture id.
  void* imgui_texture_id() const;

 private:
  unsigned texture_ = 0;
  int width_ = 0, height_ = 0;
};

}  // namespace shclip::host
