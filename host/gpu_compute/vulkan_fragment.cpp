// The Vulkan fragment backend: integrate_queries.frag, one fragment per query, the way a renderer's
// lighting pass calls the library. Query i is the fragment at pixel (i % 64, i / 64) of a
// 64-pixel-wide target with no attachments (the shader writes its results to the storage buffer,
// which needs the device feature fragmentStoresAndAtomics); one full-screen triangle per batch.
//
// Why a fragment backend on Vulkan at all: Mesa's lavapipe turns every compute shader into an LLVM
// coroutine, and LLVM 15 spends 97-99% of the compute pipeline's 1,312 s compile (order 4, 32
// vertices) building its frame; a fragment shader is not a coroutine (glsl/README.md, "Vulkan
// (lavapipe): where the time goes").
#include <vulkan/vulkan.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>

#include "gpu_compute.h"
#include "vulkan_context.h"
#include "vulkan_query_backend.h"
#include "vulkan_query_pipeline.h"

namespace shclip::gpu {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

VkShaderModule create_module(VkDevice device, std::span<const std::uint32_t> spirv) {
  VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  info.codeSize = spirv.size_bytes();
  info.pCode = spirv.data();
  VkShaderModule module = VK_NULL_HANDLE;
  check_vulkan(vkCreateShaderModule(device, &info, nullptr, &module), "vkCreateShaderModule");
  return module;
}

class VulkanFragmentBackend final : public VulkanQueryBackend {
 public:
  ~VulkanFragmentBackend() override {
    if (!context_ || !context_->device()) return;
    vkDeviceWaitIdle(device_);
    if (framebuffer_) vkDestroyFramebuffer(device_, framebuffer_, nullptr);
    if (render_pass_) vkDestroyRenderPass(device_, render_pass_, nullptr);
    if (vertex_module_) vkDestroyShaderModule(device_, vertex_module_, nullptr);
  }

  void run(QueryBatch& batch) override {
    if (batch.empty()) return;
    const auto rows = static_cast<std::uint32_t>((batch.size() + kWorkgroupSize - 1) / kWorkgroupSize);
    if (rows > max_rows_)
      throw std::runtime_error("the Vulkan fragment backend draws at most " + std::to_string(max_rows_) +
                               " rows of 64 queries (maxFramebufferHeight) in one batch; this batch has " +
                               std::to_string(batch.size()) + " queries");
    buffers_.upload(*context_, layout_.set, batch);
    ensure_framebuffer(rows);
    const VkPipeline pipeline = pipeline_for(shader_tier(batch.max_order(), batch.max_vertex_count()), rows);
    draw(pipeline, rows, rows);
    buffers_.read_results(batch);
  }

  void initialise(IntegrationMethod method) {
    context_ = std::make_unique<VulkanContext>(
        "shclip", [](const VkQueueFamilyProperties& family) { return (family.queueFlags & VK_QUEUE_GRAPHICS_BIT) != 0; },
        "a graphics queue");
    VkPhysicalDeviceFeatures supported{};
    vkGetPhysicalDeviceFeatures(context_->physical_device(), &supported);
    if (!supported.fragmentStoresAndAtomics)
      throw std::runtime_error("the Vulkan device " + context_->description() +
                               " lacks fragmentStoresAndAtomics, which the fragment backend needs");
    VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    features.features.fragmentStoresAndAtomics = VK_TRUE;
    context_->create_device(&features);
    device_ = context_->device();
    description_ = context_->description() + " (fragment shader)";
    max_rows_ = context_->physical_device_properties().limits.maxFramebufferHeight;

    method_ = method;
    create_query_layout(device_, layout_, VK_SHADER_STAGE_FRAGMENT_BIT);
    commands_ = context_->create_commands();
    vertex_module_ = create_module(device_, vulkan_full_screen_triangle_spirv());

    // One subpass and no attachments: the fragments' only output is the storage buffer.
    VkSubpassDescription subpass{};
    subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    VkRenderPassCreateInfo pass_info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
    pass_info.subpassCount = 1;
    pass_info.pSubpasses = &subpass;
    check_vulkan(vkCreateRenderPass(device_, &pass_info, nullptr, &render_pass_), "vkCreateRenderPass");
  }

 private:
  // One full-screen triangle over the 64 x `rows` target, its fragments cut to the first
  // `scissor_rows` rows; waits for it.
  void draw(VkPipeline pipeline, std::uint32_t rows, std::uint32_t scissor_rows) {
    context_->begin(commands_);
    record_host_to_shader_barrier(commands_.buffer, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT);
    VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    begin.renderPass = render_pass_;
    begin.framebuffer = framebuffer_;
    begin.renderArea.extent = {static_cast<std::uint32_t>(kWorkgroupSize), rows};
    vkCmdBeginRenderPass(commands_.buffer, &begin, VK_SUBPASS_CONTENTS_INLINE);
    vkCmdBindPipeline(commands_.buffer, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    vkCmdBindDescriptorSets(commands_.buffer, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.pipeline_layout, 0, 1,
                            &layout_.set, 0, nullptr);
    const VkViewport viewport{0, 0, float(kWorkgroupSize), float(rows), 0, 1};
    const VkRect2D scissor{{0, 0}, {static_cast<std::uint32_t>(kWorkgroupSize), scissor_rows}};
    vkCmdSetViewport(commands_.buffer, 0, 1, &viewport);
    vkCmdSetScissor(commands_.buffer, 0, 1, &scissor);
    vkCmdDraw(commands_.buffer, 3, 1, 0, 0);
    vkCmdEndRenderPass(commands_.buffer);
    record_shader_to_host_barrier(commands_.buffer, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT);
    context_->submit_and_wait(commands_);
  }

  // A framebuffer without attachments of 64 x `rows` pixels or more.
  void ensure_framebuffer(std::uint32_t rows) {
    if (framebuffer_ && rows <= framebuffer_rows_) return;
    if (framebuffer_) {
      vkDeviceWaitIdle(device_);
      vkDestroyFramebuffer(device_, framebuffer_, nullptr);
      framebuffer_ = VK_NULL_HANDLE;
    }
    VkFramebufferCreateInfo info{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
    info.renderPass = render_pass_;
    info.width = kWorkgroupSize;
    info.height = rows;
    info.layers = 1;
    check_vulkan(vkCreateFramebuffer(device_, &info, nullptr, &framebuffer_), "vkCreateFramebuffer");
    framebuffer_rows_ = rows;
  }

  // The pipeline for one shader tier, created on first use and drawn once over the first row of
  // the target (the batch's buffers are bound), since lavapipe compiles the fragment shader at
  // its first draw: so compile_seconds() holds the compile.
  VkPipeline pipeline_for(ShaderTier tier, std::uint32_t rows) {
    if (const auto found = pipelines_.find(tier); found != pipelines_.end()) return found->second;
    const auto start = std::chrono::steady_clock::now();
    const VkShaderModule fragment_module =
        create_module(device_, vulkan_integrate_queries_spirv(method_, tier, QueryShaderStage::fragment));
    const std::int32_t budget = small_polygon_loop_budget();
    const VkSpecializationMapEntry entry{0, 0, sizeof budget};
    const VkSpecializationInfo specialization{1, &entry, sizeof budget, &budget};
    VkPipelineShaderStageCreateInfo stages[2] = {{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO},
                                                 {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO}};
    stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
    stages[0].module = vertex_module_;
    stages[0].pName = "main";
    stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
    stages[1].module = fragment_module;
    stages[1].pName = "main";
    stages[1].pSpecializationInfo = &specialization;

    VkPipelineVertexInputStateCreateInfo vertex_input{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    viewport.viewportCount = 1;
    viewport.scissorCount = 1;
    VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    raster.polygonMode = VK_POLYGON_MODE_FILL;
    raster.cullMode = VK_CULL_MODE_NONE;
    raster.lineWidth = 1;
    VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
    VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    const VkDynamicState dynamic_states[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
    VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
    dynamic.dynamicStateCount = 2;
    dynamic.pDynamicStates = dynamic_states;

    VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
    info.stageCount = 2;
    info.pStages = stages;
    info.pVertexInputState = &vertex_input;
    info.pInputAssemblyState = &assembly;
    info.pViewportState = &viewport;
    info.pRasterizationState = &raster;
    info.pMultisampleState = &multisample;
    info.pColorBlendState = &blend;
    info.pDynamicState = &dynamic;
    info.layout = layout_.pipeline_layout;
    info.renderPass = render_pass_;
    VkPipeline pipeline = VK_NULL_HANDLE;
    const VkResult result = vkCreateGraphicsPipelines(device_, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline);
    vkDestroyShaderModule(device_, fragment_module, nullptr);
    check_vulkan(result, "vkCreateGraphicsPipelines");
    draw(pipeline, rows, 1);
    compile_seconds_ += seconds_since(start);
    pipelines_.emplace(tier, pipeline);
    return pipeline;
  }

  VkShaderModule vertex_module_ = VK_NULL_HANDLE;
  VkRenderPass render_pass_ = VK_NULL_HANDLE;
  VkFramebuffer framebuffer_ = VK_NULL_HANDLE;
  std::uint32_t framebuffer_rows_ = 0;
  std::uint32_t max_rows_ = 0;
};

}  // namespace

std::unique_ptr<ComputeBackend> make_vulkan_fragment_backend(IntegrationMethod method, std::string& error) {
  return VulkanQueryBackend::create<VulkanFragmentBackend>(method, error);
}

std::unique_ptr<ComputeBackend> make_vulkan_backend(IntegrationMethod method, std::string& error) {
  const char* stage = std::getenv("SHCLIP_VULKAN_QUERY_STAGE");
  const std::string choice = stage ? stage : "";
  if (choice == "fragment") return make_vulkan_fragment_backend(method, error);
  if (!choice.empty() && choice != "compute") {
    error = "SHCLIP_VULKAN_QUERY_STAGE is '" + choice + "': it must be compute or fragment";
    return nullptr;
  }
  std::unique_ptr<ComputeBackend> compute = make_vulkan_compute_backend(method, error);
  // The compute backend compiles lazily, so asking it for its device costs only the device.
  if (compute && choice.empty() && is_cpu_driver(compute->device_description())) {
    compute.reset();
    return make_vulkan_fragment_backend(method, error);
  }
  return compute;
}

}  // namespace shclip::gpu
