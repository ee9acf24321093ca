#include "vulkan_deferred_renderer.h"

#include <vulkan/vulkan.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <glm/mat4x4.hpp>

#include "brdf_sh_table.h"
#include "gpu_compute.h"
#include "render_plan.h"
#include "render_scene_data.h"
#include "shclip/errors.h"
#include "shclip/ltc.h"
#include "vulkan_context.h"
#include "vulkan_render_shaders.h"

#ifndef SHCLIP_BRDF_SH_TABLE_ROUGHNESS_COUNT
#error "the BRDF SH grid the SPIR-V was compiled for must be defined (CMakeLists.txt: vulkan_render_brdf_sh_grid)"
#endif

namespace shclip::host {
namespace {

constexpr int kGbufferTargetCount = 4;
constexpr VkFormat kColorFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

// The push-constant block GbufferParameters of gbuffer.vert/.frag (std430).
struct GbufferPushConstants {
  float view_projection[16];
  float diffuse_color[3];
  float roughness;
  float specular_f0[3];
  float phong_exponent;
  std::int32_t pixel_kind;
  std::int32_t material_index;
  std::int32_t double_sided;
};
static_assert(offsetof(GbufferPushConstants, diffuse_color) == 64 && offsetof(GbufferPushConstants, specular_f0) == 80 &&
              offsetof(GbufferPushConstants, pixel_kind) == 96 && sizeof(GbufferPushConstants) == 108);

// The push-constant block RenderLightingParameters of lighting.frag (the mc members are read by
// the mc variant only).
struct LightingPushConstants {
  float camera_position[3];
  std::int32_t light_count;
  std::int32_t mc_frame_index;
  std::int32_t mc_first_frame;
  std::int32_t mc_samples_per_frame;
};
static_assert(sizeof(LightingPushConstants) == 28);

using gpu::check_vulkan;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The SPIR-V module name of a lighting variant (vulkan_render_shaders.h).
std::string lighting_module_name(ShadingMethod method, int order) {
  switch (method) {
    case ShadingMethod::sh: return "lighting.sh." + std::to_string(order);
    case ShadingMethod::sh_legendre: return "lighting.sh-legendre." + std::to_string(order);
    case ShadingMethod::ltc: return "lighting.ltc";
    case ShadingMethod::arvo: return "lighting.arvo";
    case ShadingMethod::mc: return "lighting.mc";
    default: return "";
  }
}

using Buffer = gpu::VulkanBuffer;

struct Image {
  VkImage image = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
};

struct Mesh {
  Buffer vertices, indices;
  std::uint32_t index_count = 0;
  int index = 0;  // material index (meshes) or light index (emitters)
};

}  // namespace

struct VulkanDeferredRenderer::Implementation {
  const Scene& scene;
  int width = 0, height = 0;
  std::string description;

  std::unique_ptr<gpu::VulkanContext> context;
  VkDevice device = VK_NULL_HANDLE;  // context->device()
  bool depth_clip_control = false;  // VK_EXT_depth_clip_control enabled: OpenGL's [-1, 1] depth
  double timestamp_period_nanoseconds = 1;

  gpu::VulkanCommands commands;
  VkQueryPool query_pool = VK_NULL_HANDLE;

  // Two radiance targets: mc's ping-pong (frame k writes target k % 2 and reads the other's
  // running mean); the other methods use target 0.
  Image gbuffer_targets[kGbufferTargetCount], depth_target, radiance_targets[2], ltc_textures[2];
  Buffer light_buffer, brdf_sh_buffer, staging;
  std::vector<Mesh> meshes, lights;
  VkSampler nearest_sampler = VK_NULL_HANDLE, linear_sampler = VK_NULL_HANDLE;

  VkRenderPass gbuffer_pass = VK_NULL_HANDLE, lighting_pass = VK_NULL_HANDLE;
  VkFramebuffer gbuffer_framebuffer = VK_NULL_HANDLE, lighting_framebuffers[2] = {VK_NULL_HANDLE, VK_NULL_HANDLE};
  VkPipelineLayout gbuffer_layout = VK_NULL_HANDLE, lighting_layout = VK_NULL_HANDLE;
  VkPipeline gbuffer_culled = VK_NULL_HANDLE, gbuffer_unculled = VK_NULL_HANDLE;
  VkDescriptorSetLayout set_layout = VK_NULL_HANDLE;
  VkDescriptorPool descriptor_pool = VK_NULL_HANDLE;
  VkDescriptorSet descriptor_sets[2] = {VK_NULL_HANDLE, VK_NULL_HANDLE};  // set t: history = target 1 - t
  std::map<std::pair<ShadingMethod, int>, VkPipeline> lighting_pipelines;
  glm::mat4 view_projection{1.0f};
  int brdf_sh_order = 0;
  int monte_carlo_samples_per_frame = 1, monte_carlo_first_frame = 0;
  // lighting.frag's specialization constant 0: the small-polygon rule's loop budget per light
  // (SHCLIP_SMALL_POLYGON_LOOP_BUDGET) for a CPU driver, else no limit.
  std::int32_t small_polygon_loop_budget = std::numeric_limits<std::int32_t>::max();

  Implementation(const Scene& scene_, int width_, int height_) : scene(scene_), width(width_), height(height_) {}

  ~Implementation() {
    if (device) {
      vkDeviceWaitIdle(device);
      for (auto& [key, pipeline] : lighting_pipelines) vkDestroyPipeline(device, pipeline, nullptr);
      for (VkPipeline pipeline : {gbuffer_culled, gbuffer_unculled})
        if (pipeline) vkDestroyPipeline(device, pipeline, nullptr);
      for (VkPipelineLayout layout : {gbuffer_layout, lighting_layout})
        if (layout) vkDestroyPipelineLayout(device, layout, nullptr);
      if (descriptor_pool) vkDestroyDescriptorPool(device, descriptor_pool, nullptr);
      if (set_layout) vkDestroyDescriptorSetLayout(device, set_layout, nullptr);
      for (VkFramebuffer framebuffer : {gbuffer_framebuffer, lighting_framebuffers[0], lighting_framebuffers[1]})
        if (framebuffer) vkDestroyFramebuffer(device, framebuffer, nullptr);
      for (VkRenderPass pass : {gbuffer_pass, lighting_pass})
        if (pass) vkDestroyRenderPass(device, pass, nullptr);
      for (VkSampler sampler : {nearest_sampler, linear_sampler})
        if (sampler) vkDestroySampler(device, sampler, nullptr);
      for (Image& image : gbuffer_targets) release(image);
      release(depth_target);
      for (Image& image : radiance_targets) release(image);
      for (Image& image : ltc_textures) release(image);
      for (std::vector<Mesh>* list : {&meshes, &lights})
        for (Mesh& mesh : *list) {
          release(mesh.vertices);
          release(mesh.indices);
        }
      release(light_buffer);
      release(brdf_sh_buffer);
      release(staging);
      if (query_pool) vkDestroyQueryPool(device, query_pool, nullptr);
      context->destroy(commands);
    }
  }

  void release(Buffer& b) { context->destroy(b); }
  void release(Image& image) {
    if (image.view) vkDestroyImageView(device, image.view, nullptr);
    if (image.image) vkDestroyImage(device, image.image, nullptr);
    if (image.memory) vkFreeMemory(device, image.memory, nullptr);
    image = Image{};
  }

  void create_device() {
    context = std::make_unique<gpu::VulkanContext>(
        "shclip-render",
        [](const VkQueueFamilyProperties& family) {
          return (family.queueFlags & VK_QUEUE_GRAPHICS_BIT) && family.timestampValidBits > 0;
        },
        "a graphics queue and timestamps");
    const VkPhysicalDevice physical_device = context->physical_device();
    timestamp_period_nanoseconds = context->physical_device_properties().limits.timestampPeriod;
    description = context->description();
    if (gpu::is_cpu_driver(description))
      small_polygon_loop_budget = gpu::cpu_driver_loop_budget(static_cast<int>(scene.lights.size()));

    // VK_EXT_depth_clip_control, where offered: clip-space z in [-1, 1] as in OpenGL.
    std::uint32_t extension_count = 0;
    vkEnumerateDeviceExtensionProperties(physical_device, nullptr, &extension_count, nullptr);
    std::vector<VkExtensionProperties> extensions(extension_count);
    vkEnumerateDeviceExtensionProperties(physical_device, nullptr, &extension_count, extensions.data());
    bool has_depth_clip_control = false;
    for (const VkExtensionProperties& extension : extensions)
      has_depth_clip_control |= std::strcmp(extension.extensionName, VK_EXT_DEPTH_CLIP_CONTROL_EXTENSION_NAME) == 0;
    VkPhysicalDeviceDepthClipControlFeaturesEXT clip_control{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DEPTH_CLIP_CONTROL_FEATURES_EXT};
    if (has_depth_clip_control) {
      VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
      features.pNext = &clip_control;
      vkGetPhysicalDeviceFeatures2(physical_device, &features);
      depth_clip_control = clip_control.depthClipControl == VK_TRUE;
    }

    // Linear filtering of RGBA32F (the LTC table, as OpenGL samples it).
    VkFormatProperties format_properties;
    vkGetPhysicalDeviceFormatProperties(physical_device, kColorFormat, &format_properties);
    const VkFormatFeatureFlags needed = VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT | VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT |
                                        VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT;
    if ((format_properties.optimalTilingFeatures & needed) != needed)
      throw std::runtime_error("Vulkan: " + description +
                               " cannot render to and linearly filter R32G32B32A32_SFLOAT images");

    VkPhysicalDeviceDepthClipControlFeaturesEXT enabled_clip_control{
        VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DEPTH_CLIP_CONTROL_FEATURES_EXT};
    enabled_clip_control.depthClipControl = VK_TRUE;
    if (depth_clip_control) context->create_device(&enabled_clip_control, {VK_EXT_DEPTH_CLIP_CONTROL_EXTENSION_NAME});
    else context->create_device();
    device = context->device();

    commands = context->create_commands();
    VkQueryPoolCreateInfo query_info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    query_info.queryType = VK_QUERY_TYPE_TIMESTAMP;
    query_info.queryCount = 3;  // frame start, G-buffer end (= lighting start), lighting end
    check_vulkan(vkCreateQueryPool(device, &query_info, nullptr, &query_pool), "vkCreateQueryPool");
  }

  // A host-visible, host-coherent buffer, mapped, filled with `data` when given.
  Buffer make_buffer(VkDeviceSize size, VkBufferUsageFlags usage, const void* data = nullptr) {
    Buffer b = context->create_host_visible_buffer(std::max<VkDeviceSize>(size, 16), usage);
    if (data) std::memcpy(b.mapped, data, static_cast<std::size_t>(size));
    return b;
  }

  Image make_image(int image_width, int image_height, VkFormat format, VkImageUsageFlags usage) {
    Image image;
    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = format;
    info.extent = {static_cast<std::uint32_t>(image_width), static_cast<std::uint32_t>(image_height), 1};
    info.mipLevels = 1;
    info.arrayLayers = 1;
    info.samples = VK_SAMPLE_COUNT_1_BIT;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    check_vulkan(vkCreateImage(device, &info, nullptr, &image.image), "vkCreateImage");
    VkMemoryRequirements requirements;
    vkGetImageMemoryRequirements(device, image.image, &requirements);
    image.memory = context->allocate_memory(requirements, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, 0);
    check_vulkan(vkBindImageMemory(device, image.image, image.memory, 0), "vkBindImageMemory");
    VkImageViewCreateInfo view_info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    view_info.image = image.image;
    view_info.viewType = VK_IMAGE_VIEW_TYPE_2D;
    view_info.format = format;
    view_info.subresourceRange = {
        format == kDepthFormat ? VkImageAspectFlags(VK_IMAGE_ASPECT_DEPTH_BIT) : VkImageAspectFlags(VK_IMAGE_ASPECT_COLOR_BIT),
        0, 1, 0, 1};
    check_vulkan(vkCreateImageView(device, &view_info, nullptr, &image.view), "vkCreateImageView");
    return image;
  }

  void begin_commands() { context->begin(commands); }
  void submit_and_wait() { context->submit_and_wait(commands); }

  static void image_barrier(VkCommandBuffer commands, VkImage image, VkImageLayout from, VkImageLayout to,
                            VkAccessFlags source_access, VkAccessFlags destination_access,
                            VkPipelineStageFlags source_stage, VkPipelineStageFlags destination_stage) {
    gpu::image_barrier(commands, image, from, to, source_access, destination_access, source_stage, destination_stage);
  }

  // The two LTC textures (64 x 64 RGBA32F, texel x = roughness index, y = view index:
  // glsl/shclip/ltc.glsl), uploaded through the staging buffer.
  void upload_ltc_table(const LtcTable& ltc_table) {
    const std::size_t texels = static_cast<std::size_t>(kLtcTableSize) * kLtcTableSize;
    const std::vector<float> values = ltc_texture_texels(ltc_table);  // the matrix texture, then the albedo texture
    std::memcpy(staging.mapped, values.data(), values.size() * sizeof(float));
    begin_commands();
    for (int t = 0; t < 2; ++t) {
      ltc_textures[t] = make_image(kLtcTableSize, kLtcTableSize, kColorFormat,
                                   VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT);
      image_barrier(commands.buffer, ltc_textures[t].image, VK_IMAGE_LAYOUT_UNDEFINED,
                    VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 0, VK_ACCESS_TRANSFER_WRITE_BIT,
                    VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT);
      VkBufferImageCopy region{};
      region.bufferOffset = static_cast<VkDeviceSize>(t) * texels * 4 * sizeof(float);
      region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
      region.imageExtent = {static_cast<std::uint32_t>(kLtcTableSize), static_cast<std::uint32_t>(kLtcTableSize), 1};
      vkCmdCopyBufferToImage(commands.buffer, staging.buffer, ltc_textures[t].image,
                             VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
      image_barrier(commands.buffer, ltc_textures[t].image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                    VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_SHADER_READ_BIT,
                    VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT);
    }
    submit_and_wait();
  }

  void create_targets_and_passes() {
    const VkImageUsageFlags color_usage =
        VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    for (Image& target : gbuffer_targets) target = make_image(width, height, kColorFormat, color_usage);
    depth_target = make_image(width, height, kDepthFormat, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT);
    for (Image& target : radiance_targets) target = make_image(width, height, kColorFormat, color_usage);

    // G-buffer pass: cleared targets, left readable by the lighting pass's shader (and by
    // render_gbuffer's copies, which move them to TRANSFER_SRC themselves).
    VkAttachmentDescription attachments[kGbufferTargetCount + 1] = {};
    VkAttachmentReference color_references[kGbufferTargetCount];
    for (int i = 0; i < kGbufferTargetCount; ++i) {
      attachments[i].format = kColorFormat;
      attachments[i].samples = VK_SAMPLE_COUNT_1_BIT;
      attachments[i].loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
      attachments[i].storeOp = VK_ATTACHMENT_STORE_OP_STORE;
      attachments[i].stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
      attachments[i].stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
      attachments[i].initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
      attachments[i].finalLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
      color_references[i] = {static_cast<std::uint32_t>(i), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    }
    VkAttachmentDescription& depth = attachments[kGbufferTargetCount];
    depth.format = kDepthFormat;
    depth.samples = VK_SAMPLE_COUNT_1_BIT;
    depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    depth.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    depth.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    depth.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    depth.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    depth.finalLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
    const VkAttachmentReference depth_reference{kGbufferTargetCount, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
    VkSubpassDescription subpass{};
    subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    subpass.colorAttachmentCount = kGbufferTargetCount;
    subpass.pColorAttachments = color_references;
    subpass.pDepthStencilAttachment = &depth_reference;
    // Before: the previous frame's lighting pass read the targets, a copy may have read them.
    // After: the lighting pass's fragment shader and render_gbuffer's copies read them.
    VkSubpassDependency dependencies[2] = {};
    dependencies[0].srcSubpass = VK_SUBPASS_EXTERNAL;
    dependencies[0].dstSubpass = 0;
    dependencies[0].srcStageMask = VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT |
                                   VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
    dependencies[0].dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT |
                                   VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
    dependencies[0].srcAccessMask = VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
    dependencies[0].dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                                    VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
    dependencies[1].srcSubpass = 0;
    dependencies[1].dstSubpass = VK_SUBPASS_EXTERNAL;
    dependencies[1].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    dependencies[1].dstStageMask = VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT;
    dependencies[1].srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    dependencies[1].dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_TRANSFER_READ_BIT;
    VkRenderPassCreateInfo pass_info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
    pass_info.attachmentCount = kGbufferTargetCount + 1;
    pass_info.pAttachments = attachments;
    pass_info.subpassCount = 1;
    pass_info.pSubpasses = &subpass;
    pass_info.dependencyCount = 2;
    pass_info.pDependencies = dependencies;
    check_vulkan(vkCreateRenderPass(device, &pass_info, nullptr, &gbuffer_pass), "vkCreateRenderPass (G-buffer)");

    // Lighting pass: every pixel is written (the full-screen triangle), left for the copy.
    VkAttachmentDescription radiance = attachments[0];
    radiance.loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    radiance.finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    const VkAttachmentReference radiance_reference{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkSubpassDescription lighting_subpass{};
    lighting_subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    lighting_subpass.colorAttachmentCount = 1;
    lighting_subpass.pColorAttachments = &radiance_reference;
    VkSubpassDependency lighting_dependencies[2] = {};
    lighting_dependencies[0].srcSubpass = VK_SUBPASS_EXTERNAL;
    lighting_dependencies[0].dstSubpass = 0;
    // The previous readback, and mc's previous frame reading this target as its history.
    lighting_dependencies[0].srcStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT | VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT;
    lighting_dependencies[0].dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    lighting_dependencies[0].dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    lighting_dependencies[1].srcSubpass = 0;
    lighting_dependencies[1].dstSubpass = VK_SUBPASS_EXTERNAL;
    lighting_dependencies[1].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    lighting_dependencies[1].dstStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
    lighting_dependencies[1].srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    lighting_dependencies[1].dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
    pass_info.attachmentCount = 1;
    pass_info.pAttachments = &radiance;
    pass_info.pSubpasses = &lighting_subpass;
    pass_info.pDependencies = lighting_dependencies;
    check_vulkan(vkCreateRenderPass(device, &pass_info, nullptr, &lighting_pass), "vkCreateRenderPass (lighting)");

    VkImageView gbuffer_views[kGbufferTargetCount + 1];
    for (int i = 0; i < kGbufferTargetCount; ++i) gbuffer_views[i] = gbuffer_targets[i].view;
    gbuffer_views[kGbufferTargetCount] = depth_target.view;
    VkFramebufferCreateInfo framebuffer_info{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
    framebuffer_info.renderPass = gbuffer_pass;
    framebuffer_info.attachmentCount = kGbufferTargetCount + 1;
    framebuffer_info.pAttachments = gbuffer_views;
    framebuffer_info.width = static_cast<std::uint32_t>(width);
    framebuffer_info.height = static_cast<std::uint32_t>(height);
    framebuffer_info.layers = 1;
    check_vulkan(vkCreateFramebuffer(device, &framebuffer_info, nullptr, &gbuffer_framebuffer), "vkCreateFramebuffer");
    framebuffer_info.renderPass = lighting_pass;
    framebuffer_info.attachmentCount = 1;
    for (int t = 0; t < 2; ++t) {
      framebuffer_info.pAttachments = &radiance_targets[t].view;
      check_vulkan(vkCreateFramebuffer(device, &framebuffer_info, nullptr, &lighting_framebuffers[t]), "vkCreateFramebuffer");
    }
  }

  VkShaderModule shader_module(const std::string& name) const {
    const std::span<const std::uint32_t> words = vulkan_render_spirv(name);
    if (words.empty()) throw std::runtime_error("no SPIR-V module '" + name + "' built in");
    VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    info.codeSize = words.size_bytes();
    info.pCode = words.data();
    VkShaderModule module = VK_NULL_HANDLE;
    check_vulkan(vkCreateShaderModule(device, &info, nullptr, &module), "vkCreateShaderModule");
    return module;
  }

  // A graphics pipeline of the two modules; `gbuffer` selects the G-buffer pass's state.
  VkPipeline make_pipeline(const std::string& vertex_name, const std::string& fragment_name, bool gbuffer, bool cull) {
    const VkShaderModule vertex = shader_module(vertex_name);
    VkShaderModule fragment = VK_NULL_HANDLE;
    try {
      fragment = shader_module(fragment_name);
    } catch (...) {
      vkDestroyShaderModule(device, vertex, nullptr);
      throw;
    }
    VkPipelineShaderStageCreateInfo stages[2] = {{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO},
                                                 {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO}};
    stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
    stages[0].module = vertex;
    stages[0].pName = "main";
    stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
    stages[1].module = fragment;
    stages[1].pName = "main";
    // Ignored by modules without the constant (Vulkan 1.1, 10.8: map entries need not be used).
    const VkSpecializationMapEntry budget_entry{0, 0, sizeof small_polygon_loop_budget};
    const VkSpecializationInfo specialization{1, &budget_entry, sizeof small_polygon_loop_budget,
                                              &small_polygon_loop_budget};
    stages[1].pSpecializationInfo = &specialization;

    // Interleaved position + normal (as the OpenGL vertex arrays); nothing for the full-screen triangle.
    const VkVertexInputBindingDescription binding{0, 6 * sizeof(float), VK_VERTEX_INPUT_RATE_VERTEX};
    const VkVertexInputAttributeDescription attributes[2] = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0},
                                                             {1, 0, VK_FORMAT_R32G32B32_SFLOAT, 3 * sizeof(float)}};
    VkPipelineVertexInputStateCreateInfo vertex_input{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    if (gbuffer) {
      vertex_input.vertexBindingDescriptionCount = 1;
      vertex_input.pVertexBindingDescriptions = &binding;
      vertex_input.vertexAttributeDescriptionCount = 2;
      vertex_input.pVertexAttributeDescriptions = attributes;
    }
    VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;

    // The viewport transform is OpenGL's formula, so with OpenGL's matrices every vertex lands on
    // the same framebuffer coordinates and memory row r holds OpenGL's row r (row 0 the image's
    // bottom): both passes see OpenGL's gl_FragCoord (mc's seeds depend on it), and the readback
    // flips the rows as OpenGL's does.
    VkViewport viewport{0.0f, 0.0f, static_cast<float>(width), static_cast<float>(height), 0.0f, 1.0f};
    const VkRect2D scissor{{0, 0}, {static_cast<std::uint32_t>(width), static_cast<std::uint32_t>(height)}};
    VkPipelineViewportDepthClipControlCreateInfoEXT clip_control{
        VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_DEPTH_CLIP_CONTROL_CREATE_INFO_EXT};
    clip_control.negativeOneToOne = VK_TRUE;
    VkPipelineViewportStateCreateInfo viewport_state{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    if (depth_clip_control && gbuffer) viewport_state.pNext = &clip_control;
    viewport_state.viewportCount = 1;
    viewport_state.pViewports = &viewport;
    viewport_state.scissorCount = 1;
    viewport_state.pScissors = &scissor;

    VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    raster.polygonMode = VK_POLYGON_MODE_FILL;
    raster.cullMode = cull ? VK_CULL_MODE_BACK_BIT : VK_CULL_MODE_NONE;
    // glTF's and the lights' fronts are counter-clockwise in OpenGL's window coordinates (y up);
    // Vulkan's facing uses the same coordinates with y taken as down (the area's sign flips), so
    // they are "clockwise" here: the same triangles are culled as by GL_CCW + GL_BACK.
    raster.frontFace = VK_FRONT_FACE_CLOCKWISE;
    raster.lineWidth = 1.0f;
    VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
    VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
    depth.depthTestEnable = gbuffer ? VK_TRUE : VK_FALSE;
    depth.depthWriteEnable = gbuffer ? VK_TRUE : VK_FALSE;
    depth.depthCompareOp = VK_COMPARE_OP_LESS;  // a light exactly at a surface's depth stays hidden, as in OpenGL
    VkPipelineColorBlendAttachmentState blend[kGbufferTargetCount] = {};
    for (VkPipelineColorBlendAttachmentState& target : blend)
      target.colorWriteMask =
          VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
    VkPipelineColorBlendStateCreateInfo blend_state{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    blend_state.attachmentCount = gbuffer ? kGbufferTargetCount : 1;
    blend_state.pAttachments = blend;

    VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
    info.stageCount = 2;
    info.pStages = stages;
    info.pVertexInputState = &vertex_input;
    info.pInputAssemblyState = &assembly;
    info.pViewportState = &viewport_state;
    info.pRasterizationState = &raster;
    info.pMultisampleState = &multisample;
    info.pDepthStencilState = &depth;
    info.pColorBlendState = &blend_state;
    info.layout = gbuffer ? gbuffer_layout : lighting_layout;
    info.renderPass = gbuffer ? gbuffer_pass : lighting_pass;
    VkPipeline pipeline = VK_NULL_HANDLE;
    const VkResult result = vkCreateGraphicsPipelines(device, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline);
    vkDestroyShaderModule(device, vertex, nullptr);
    vkDestroyShaderModule(device, fragment, nullptr);
    check_vulkan(result, ("vkCreateGraphicsPipelines (" + fragment_name + ")").c_str());
    return pipeline;
  }

  void create_layouts_and_descriptors() {
    VkPushConstantRange gbuffer_range{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                                      sizeof(GbufferPushConstants)};
    VkPipelineLayoutCreateInfo layout_info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layout_info.pushConstantRangeCount = 1;
    layout_info.pPushConstantRanges = &gbuffer_range;
    check_vulkan(vkCreatePipelineLayout(device, &layout_info, nullptr, &gbuffer_layout), "vkCreatePipelineLayout");

    // lighting.frag under SHCLIP_RENDER_VULKAN: 0 the BRDF SH table, 1 the lights (storage
    // buffers); 2..5 the G-buffer targets, 6, 7 the LTC textures, 8 mc's previous running mean
    // (combined image samplers).
    constexpr std::uint32_t kBindingCount = 9;
    VkDescriptorSetLayoutBinding bindings[kBindingCount] = {};
    for (std::uint32_t i = 0; i < kBindingCount; ++i) {
      bindings[i].binding = i;
      bindings[i].descriptorType = i < 2 ? VK_DESCRIPTOR_TYPE_STORAGE_BUFFER : VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
      bindings[i].descriptorCount = 1;
      bindings[i].stageFlags = VK_SHADER_STAGE_FRAGMENT_BIT;
    }
    VkDescriptorSetLayoutCreateInfo set_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    set_info.bindingCount = kBindingCount;
    set_info.pBindings = bindings;
    check_vulkan(vkCreateDescriptorSetLayout(device, &set_info, nullptr, &set_layout), "vkCreateDescriptorSetLayout");
    VkPushConstantRange lighting_range{VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(LightingPushConstants)};
    layout_info.setLayoutCount = 1;
    layout_info.pSetLayouts = &set_layout;
    layout_info.pPushConstantRanges = &lighting_range;
    check_vulkan(vkCreatePipelineLayout(device, &layout_info, nullptr, &lighting_layout), "vkCreatePipelineLayout");

    const VkDescriptorPoolSize sizes[2] = {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 2 * 2},
                                           {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 2 * (kBindingCount - 2)}};
    VkDescriptorPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    pool_info.maxSets = 2;
    pool_info.poolSizeCount = 2;
    pool_info.pPoolSizes = sizes;
    check_vulkan(vkCreateDescriptorPool(device, &pool_info, nullptr, &descriptor_pool), "vkCreateDescriptorPool");
    VkDescriptorSetAllocateInfo allocate{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    allocate.descriptorPool = descriptor_pool;
    const VkDescriptorSetLayout set_layouts[2] = {set_layout, set_layout};
    allocate.descriptorSetCount = 2;
    allocate.pSetLayouts = set_layouts;
    check_vulkan(vkAllocateDescriptorSets(device, &allocate, descriptor_sets), "vkAllocateDescriptorSets");

    VkSamplerCreateInfo sampler_info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    sampler_info.magFilter = sampler_info.minFilter = VK_FILTER_NEAREST;
    sampler_info.addressModeU = sampler_info.addressModeV = sampler_info.addressModeW =
        VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    sampler_info.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    check_vulkan(vkCreateSampler(device, &sampler_info, nullptr, &nearest_sampler), "vkCreateSampler");
    sampler_info.magFilter = sampler_info.minFilter = VK_FILTER_LINEAR;  // the LTC table: bilinear, clamped
    check_vulkan(vkCreateSampler(device, &sampler_info, nullptr, &linear_sampler), "vkCreateSampler");

    VkDescriptorBufferInfo buffer_infos[2] = {{brdf_sh_buffer.buffer, 0, VK_WHOLE_SIZE},
                                              {light_buffer.buffer, 0, VK_WHOLE_SIZE}};
    for (int set = 0; set < 2; ++set) {
      VkDescriptorImageInfo image_infos[kBindingCount - 2];
      for (int i = 0; i < kGbufferTargetCount; ++i)
        image_infos[i] = {nearest_sampler, gbuffer_targets[i].view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
      for (int t = 0; t < 2; ++t)
        image_infos[4 + t] = {linear_sampler, ltc_textures[t].view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
      image_infos[6] = {nearest_sampler, radiance_targets[1 - set].view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
      VkWriteDescriptorSet writes[kBindingCount];
      for (std::uint32_t i = 0; i < kBindingCount; ++i) {
        writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        writes[i].dstSet = descriptor_sets[set];
        writes[i].dstBinding = i;
        writes[i].descriptorCount = 1;
        writes[i].descriptorType = bindings[i].descriptorType;
        if (i < 2) writes[i].pBufferInfo = &buffer_infos[i];
        else writes[i].pImageInfo = &image_infos[i - 2];
      }
      vkUpdateDescriptorSets(device, kBindingCount, writes, 0, nullptr);
    }
  }

  void upload_scene() {
    const auto upload_mesh = [&](const InterleavedMesh& interleaved, int index) {
      const std::vector<float>& vertices = interleaved.vertices;
      const std::vector<std::uint32_t>& indices = interleaved.indices;
      Mesh mesh;
      mesh.vertices = make_buffer(vertices.size() * sizeof(float), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices.data());
      mesh.indices =
          make_buffer(indices.size() * sizeof(std::uint32_t), VK_BUFFER_USAGE_INDEX_BUFFER_BIT, indices.data());
      mesh.index_count = static_cast<std::uint32_t>(indices.size());
      mesh.index = index;
      return mesh;
    };
    for (const TriangleMesh& mesh : scene.meshes)
      meshes.push_back(upload_mesh(interleave_triangle_mesh(mesh), mesh.material_index));
    for (std::size_t l = 0; l < scene.lights.size(); ++l)
      lights.push_back(upload_mesh(interleave_light_emitter(scene.lights[l]), static_cast<int>(l)));
    const std::vector<PackedRenderLight> packed_lights = pack_render_lights(scene.lights);
    light_buffer = make_buffer(packed_lights.size() * sizeof(PackedRenderLight), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                               packed_lights.data());

    // The camera's OpenGL matrices (host/scene/camera.h), as GlDeferredRenderer; without
    // depth_clip_control the z row is remapped to Vulkan's [0, 1] (z' = (z + w) / 2), which leaves
    // x, y and w, hence the rasterised footprint, unchanged.
    const double aspect = static_cast<double>(width) / height;
    glm::dmat4 matrix = scene.camera.opengl_projection_matrix(aspect) * scene.camera.view_matrix();
    if (!depth_clip_control) {
      glm::dmat4 remap(1.0);
      remap[2][2] = 0.5;
      remap[3][2] = 0.5;
      matrix = remap * matrix;
    }
    view_projection = glm::mat4(matrix);
  }

  // Records the G-buffer pass: the meshes, then the emitters (as GlDeferredRenderer::draw_gbuffer).
  void record_gbuffer() {
    VkClearValue clears[kGbufferTargetCount + 1] = {};
    clears[kGbufferTargetCount].depthStencil = {1.0f, 0};
    VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    begin.renderPass = gbuffer_pass;
    begin.framebuffer = gbuffer_framebuffer;
    begin.renderArea = {{0, 0}, {static_cast<std::uint32_t>(width), static_cast<std::uint32_t>(height)}};
    begin.clearValueCount = kGbufferTargetCount + 1;
    begin.pClearValues = clears;
    vkCmdBeginRenderPass(commands.buffer, &begin, VK_SUBPASS_CONTENTS_INLINE);
    GbufferPushConstants constants{};
    std::memcpy(constants.view_projection, &view_projection[0][0], sizeof constants.view_projection);
    const auto draw = [&](const Mesh& mesh, bool cull) {
      vkCmdBindPipeline(commands.buffer, VK_PIPELINE_BIND_POINT_GRAPHICS, cull ? gbuffer_culled : gbuffer_unculled);
      vkCmdPushConstants(commands.buffer, gbuffer_layout, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                         sizeof constants, &constants);
      const VkDeviceSize offset = 0;
      vkCmdBindVertexBuffers(commands.buffer, 0, 1, &mesh.vertices.buffer, &offset);
      vkCmdBindIndexBuffer(commands.buffer, mesh.indices.buffer, 0, VK_INDEX_TYPE_UINT32);
      vkCmdDrawIndexed(commands.buffer, mesh.index_count, 1, 0, 0, 0);
    };
    constants.pixel_kind = static_cast<std::int32_t>(GpuPixelKind::surface);
    for (const Mesh& mesh : meshes) {
      const Material& material = scene.materials.at(static_cast<std::size_t>(mesh.index));
      constants.material_index = mesh.index;
      constants.double_sided = material.double_sided ? 1 : 0;
      for (int c = 0; c < 3; ++c) {
        constants.diffuse_color[c] = material.diffuse_color[c];
        constants.specular_f0[c] = material.specular_f0[c];
      }
      constants.roughness = material.roughness;
      constants.phong_exponent = static_cast<float>(phong_integer_exponent(material));  // as the Phong reference
      draw(mesh, !material.double_sided);
    }
    constants.pixel_kind = static_cast<std::int32_t>(GpuPixelKind::emitter);
    constants.material_index = -1;
    constants.double_sided = 0;
    constants.roughness = 0.0f;
    constants.phong_exponent = 0.0f;
    for (int c = 0; c < 3; ++c) constants.specular_f0[c] = 0.0f;
    for (const Mesh& mesh : lights) {
      const PolygonLight& light = scene.lights[static_cast<std::size_t>(mesh.index)];
      // The radiance, rounded to float exactly as the reference rounds it.
      for (int c = 0; c < 3; ++c) constants.diffuse_color[c] = static_cast<float>(light.radiance[c]);
      draw(mesh, !light.two_sided);
    }
    vkCmdEndRenderPass(commands.buffer);
  }

  // The lighting pass into radiance target `target` (descriptor set `target`: its history is the
  // other target); monte_carlo_frame is mc's frame index k (the other variants ignore it).
  void record_lighting(VkPipeline pipeline, int target = 0, int monte_carlo_frame = 0) {
    VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    begin.renderPass = lighting_pass;
    begin.framebuffer = lighting_framebuffers[target];
    begin.renderArea = {{0, 0}, {static_cast<std::uint32_t>(width), static_cast<std::uint32_t>(height)}};
    vkCmdBeginRenderPass(commands.buffer, &begin, VK_SUBPASS_CONTENTS_INLINE);
    vkCmdBindPipeline(commands.buffer, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    vkCmdBindDescriptorSets(commands.buffer, VK_PIPELINE_BIND_POINT_GRAPHICS, lighting_layout, 0, 1,
                            &descriptor_sets[target], 0, nullptr);
    LightingPushConstants constants{};
    const glm::dvec3 eye = scene.camera.position();
    for (int c = 0; c < 3; ++c) constants.camera_position[c] = static_cast<float>(eye[c]);
    constants.light_count = static_cast<std::int32_t>(scene.lights.size());
    constants.mc_frame_index = monte_carlo_frame;
    constants.mc_first_frame = monte_carlo_first_frame;
    constants.mc_samples_per_frame = monte_carlo_samples_per_frame;
    vkCmdPushConstants(commands.buffer, lighting_layout, VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof constants, &constants);
    vkCmdDraw(commands.buffer, 3, 1, 0, 0);
    vkCmdEndRenderPass(commands.buffer);
  }

  // Copies width x height RGBA float texels of `image` (in TRANSFER_SRC layout) to the staging
  // buffer at `offset` bytes (recorded; read after the submission).
  void record_copy_to_staging(VkImage image, VkDeviceSize offset) {
    VkBufferImageCopy region{};
    region.bufferOffset = offset;
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {static_cast<std::uint32_t>(width), static_cast<std::uint32_t>(height), 1};
    vkCmdCopyImageToBuffer(commands.buffer, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, staging.buffer, 1, &region);
  }
  void record_staging_to_host() {
    VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    barrier.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    barrier.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
    vkCmdPipelineBarrier(commands.buffer, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &barrier, 0,
                         nullptr, 0, nullptr);
  }
  const float* staging_floats(std::size_t offset_bytes = 0) const {
    return reinterpret_cast<const float*>(static_cast<const std::byte*>(staging.mapped) + offset_bytes);
  }
  // The RGBA texel of image pixel (x, y), y = 0 the top, in a copied target (memory row 0 the
  // bottom, as OpenGL's).
  const float* staging_texel(const float* rgba, std::size_t pixel) const {
    const std::size_t x = pixel % static_cast<std::size_t>(width), y = pixel / static_cast<std::size_t>(width);
    return rgba + ((static_cast<std::size_t>(height) - 1 - y) * static_cast<std::size_t>(width) + x) * 4;
  }

  VkPipeline lighting_pipeline(ShadingMethod method, int order, double& compile_seconds) {
    if (!shading_method_uses_order(method)) order = 0;  // one variant, whatever the order
    const auto key = std::make_pair(method, order);
    if (const auto found = lighting_pipelines.find(key); found != lighting_pipelines.end()) return found->second;
    const auto start = std::chrono::steady_clock::now();
    const VkPipeline pipeline = make_pipeline("full_screen_triangle.vert", lighting_module_name(method, order), false, false);
    compile_seconds += seconds_since(start);
    lighting_pipelines.emplace(key, pipeline);
    return pipeline;
  }
};

VulkanDeferredRenderer::VulkanDeferredRenderer(const Scene& scene, int width, int height,
                                               const GlDeferredRendererOptions& options) {
  if (width <= 0 || height <= 0)
    throw InvalidInput("render size " + std::to_string(width) + " x " + std::to_string(height) +
                       " (both must be positive)");
  // The tables first: a missing file or a grid the SPIR-V was not compiled for fails before any
  // Vulkan work.
  const RenderTables tables = load_render_tables(options);
  const std::string& brdf_path = tables.brdf_sh_table_path;
  const BrdfShTable& brdf_table = tables.brdf_sh_table;
  const BrdfShGrid& grid = brdf_table.grid();
  if (grid.roughness_count != SHCLIP_BRDF_SH_TABLE_ROUGHNESS_COUNT || grid.view_count != SHCLIP_BRDF_SH_TABLE_VIEW_COUNT ||
      brdf_table.order() != SHCLIP_BRDF_SH_TABLE_ORDER ||
      grid.minimum_roughness != static_cast<float>(SHCLIP_BRDF_SH_TABLE_MINIMUM_ROUGHNESS) ||
      grid.minimum_cos_theta_view != static_cast<float>(SHCLIP_BRDF_SH_TABLE_MINIMUM_COS_THETA_VIEW))
    throw InvalidInput("BRDF SH table " + brdf_path + ": its grid (" + std::to_string(grid.roughness_count) + " x " +
                       std::to_string(grid.view_count) + ", order " + std::to_string(brdf_table.order()) +
                       ") differs from the one the Vulkan SPIR-V was compiled for (host/render/CMakeLists.txt: "
                       "vulkan_render_brdf_sh_grid)");

  // The effects the scene calls for (host/features/render_plan.h): an effect not drawn yet is an
  // error; the SPIR-V was compiled with SHCLIP_VULKAN_RENDER_FEATURE_DEFINES (CMakeLists.txt), which
  // must hold every define of the plan. (A scene without polygon lights uses the same modules: their
  // light loop then runs zero times.)
  const RenderPlan plan = make_deferred_renderer_plan(derive_scene_features(scene), "the Vulkan deferred renderer");
  const std::string compiled_features = std::string(" ") + SHCLIP_VULKAN_RENDER_FEATURE_DEFINES + " ";
  for (const std::string& define : plan.shader_defines)
    if (compiled_features.find(" " + define + " ") == std::string::npos)
      throw NotImplementedYet("the Vulkan SPIR-V was not compiled with " + define +
                              " (host/render/CMakeLists.txt: vulkan_render_features)");

  implementation_ = std::make_unique<Implementation>(scene, width, height);
  Implementation& vk = *implementation_;
  vk.brdf_sh_order = brdf_table.order();
  vk.create_device();
  const std::vector<float>& brdf_values = brdf_table.gpu_buffer_values();
  vk.brdf_sh_buffer =
      vk.make_buffer(brdf_values.size() * sizeof(float), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, brdf_values.data());
  const VkDeviceSize target_bytes = static_cast<VkDeviceSize>(width) * height * 4 * sizeof(float);
  vk.staging = vk.make_buffer(std::max<VkDeviceSize>(2 * target_bytes, 2 * kLtcTableSize * kLtcTableSize * 4 * sizeof(float)),
                              VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT);
  vk.upload_scene();
  vk.upload_ltc_table(tables.ltc_table);
  vk.create_targets_and_passes();
  vk.create_layouts_and_descriptors();
  vk.gbuffer_culled = vk.make_pipeline("gbuffer.vert", "gbuffer.frag", true, true);
  vk.gbuffer_unculled = vk.make_pipeline("gbuffer.vert", "gbuffer.frag", true, false);
}

VulkanDeferredRenderer::~VulkanDeferredRenderer() = default;

const std::string& VulkanDeferredRenderer::device_description() const { return implementation_->description; }

GlRenderResult VulkanDeferredRenderer::render(ShadingMethod method, int order, int frames) {
  Implementation& vk = *implementation_;
  check_render_request(method, order, frames, vk.brdf_sh_order);

  GlRenderResult result;
  const bool new_variant = !vk.lighting_pipelines.count({method, shading_method_uses_order(method) ? order : 0});
  const VkPipeline pipeline = vk.lighting_pipeline(method, order, result.compile_seconds);
  // mc: frame k writes target k % 2 and reads the running mean of frames 0..k-1 from the other,
  // which the previous frame's lighting pass left in TRANSFER_SRC layout (at frame 0 its content
  // is unused: discarded by a transition from UNDEFINED, so the descriptor's layout holds).
  const bool progressive = method == ShadingMethod::mc;
  const auto record_passes = [&](int frame, bool timed) {
    const int target = progressive ? frame % 2 : 0;
    if (timed) {
      vkCmdResetQueryPool(vk.commands.buffer, vk.query_pool, 0, 3);
      vkCmdWriteTimestamp(vk.commands.buffer, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, vk.query_pool, 0);
    }
    if (progressive)
      Implementation::image_barrier(
          vk.commands.buffer, vk.radiance_targets[1 - target].image,
          frame > 0 ? VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL : VK_IMAGE_LAYOUT_UNDEFINED,
          VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT, VK_ACCESS_SHADER_READ_BIT,
          VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
          VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT);
    vk.record_gbuffer();
    if (timed) vkCmdWriteTimestamp(vk.commands.buffer, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, vk.query_pool, 1);
    vk.record_lighting(pipeline, target, frame);
    if (timed) vkCmdWriteTimestamp(vk.commands.buffer, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, vk.query_pool, 2);
  };
  if (new_variant) {  // untimed: a driver may finish compiling at the first draw
    const auto start = std::chrono::steady_clock::now();
    vk.begin_commands();
    record_passes(0, false);
    vk.submit_and_wait();
    result.compile_seconds += seconds_since(start);
  }
  for (int frame = 0; frame < frames; ++frame) {
    const auto start = std::chrono::steady_clock::now();
    vk.begin_commands();
    record_passes(frame, true);
    vk.submit_and_wait();
    std::uint64_t stamps[3] = {0, 0, 0};
    check_vulkan(vkGetQueryPoolResults(vk.device, vk.query_pool, 0, 3, sizeof stamps, stamps, sizeof(std::uint64_t),
                                VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT),
          "vkGetQueryPoolResults");
    GlFrameTimes times;
    times.wall_milliseconds = 1e3 * seconds_since(start);
    times.frame_milliseconds = static_cast<double>(stamps[2] - stamps[0]) * vk.timestamp_period_nanoseconds * 1e-6;
    times.lighting_milliseconds = static_cast<double>(stamps[2] - stamps[1]) * vk.timestamp_period_nanoseconds * 1e-6;
    result.frames.push_back(times);
  }

  // Read back: the lighting pass left the target in TRANSFER_SRC; rows flipped (row 0 the top).
  vk.begin_commands();
  vk.record_copy_to_staging(vk.radiance_targets[progressive ? (frames - 1) % 2 : 0].image, 0);
  vk.record_staging_to_host();
  vk.submit_and_wait();
  result.radiance = RgbImage(vk.width, vk.height);
  const float* rgba = vk.staging_floats();
  const std::size_t pixels = static_cast<std::size_t>(vk.width) * static_cast<std::size_t>(vk.height);
  for (std::size_t pixel = 0; pixel < pixels; ++pixel)
    for (std::size_t c = 0; c < 3; ++c) result.radiance.values[pixel * 3 + c] = vk.staging_texel(rgba, pixel)[c];
  return result;
}

void VulkanDeferredRenderer::set_monte_carlo_samples_per_frame(int samples) {
  if (samples < 1) throw InvalidInput("Monte Carlo samples per frame " + std::to_string(samples) + " (at least 1)");
  implementation_->monte_carlo_samples_per_frame = samples;
}
int VulkanDeferredRenderer::monte_carlo_samples_per_frame() const {
  return implementation_->monte_carlo_samples_per_frame;
}
void VulkanDeferredRenderer::set_monte_carlo_first_frame(int first_frame) {
  if (first_frame < 0) throw InvalidInput("Monte Carlo first frame " + std::to_string(first_frame) + " (at least 0)");
  implementation_->monte_carlo_first_frame = first_frame;
}

GpuGBuffer VulkanDeferredRenderer::render_gbuffer() {
  Implementation& vk = *implementation_;
  const VkDeviceSize target_bytes = static_cast<VkDeviceSize>(vk.width) * vk.height * 4 * sizeof(float);
  vk.begin_commands();
  vk.record_gbuffer();
  for (int i = 0; i < 2; ++i) {  // position + kind, normal + material
    Implementation::image_barrier(vk.commands.buffer, vk.gbuffer_targets[i].image, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                                  VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT,
                                  VK_ACCESS_TRANSFER_READ_BIT, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                                  VK_PIPELINE_STAGE_TRANSFER_BIT);
    vk.record_copy_to_staging(vk.gbuffer_targets[i].image, static_cast<VkDeviceSize>(i) * target_bytes);
    // Back to the layout the descriptor set names (the next G-buffer pass starts from UNDEFINED).
    Implementation::image_barrier(vk.commands.buffer, vk.gbuffer_targets[i].image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                  VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_ACCESS_TRANSFER_READ_BIT, 0,
                                  VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT);
  }
  vk.record_staging_to_host();
  vk.submit_and_wait();
  const float* position = vk.staging_floats();
  const float* normal = vk.staging_floats(static_cast<std::size_t>(target_bytes));
  GpuGBuffer gbuffer;
  gbuffer.width = vk.width;
  gbuffer.height = vk.height;
  const std::size_t pixels = static_cast<std::size_t>(vk.width) * static_cast<std::size_t>(vk.height);
  for (std::size_t p = 0; p < pixels; ++p)
    append_gbuffer_pixel(gbuffer, vk.staging_texel(position, p), vk.staging_texel(normal, p));
  return gbuffer;
}

}  // namespace shclip::host
