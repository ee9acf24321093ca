#include "gpu_integrators.h"

#include <array>
#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>

#include "shclip/errors.h"

#ifdef SHCLIP_HAVE_GPU_COMPUTE
#include "gpu_compute.h"
#endif

namespace shclip::testing {
namespace {

StabilityIntegrator gpu_column(const std::string& name, int max_order) {
  StabilityIntegrator integrator;
  integrator.name = name;
  integrator.precision = "float";
  integrator.max_order = max_order;
  return integrator;
}

StabilityIntegrator not_run(const std::string& name, int max_order, const std::string& reason) {
  StabilityIntegrator integrator = gpu_column(name, max_order);
  integrator.not_run_reason = "not run (" + reason + ")";
  return integrator;
}

#ifdef SHCLIP_HAVE_GPU_COMPUTE
// What one query of the batch answers: its index, or the batch's error for it (a rejection).
struct Answer {
  int index = -1;
  std::string error;
};

// The SIMD width that queries of one case are aligned to (llvmpipe and lavapipe: 8 lanes at 256
// bits; a GPU's wider groups only mix the cases more, which the budget does not depend on there).
constexpr int kSimdGroup = 8;

using Answers = std::map<std::string, std::vector<Answer>>;  // case name -> [order - 1]

std::vector<std::array<double, 3>> as_arrays(const std::vector<Vector3<double>>& vertices) {
  std::vector<std::array<double, 3>> out;
  for (const auto& v : vertices) out.push_back({v.x, v.y, v.z});
  return out;
}

StabilityIntegrator run_backend(const std::string& name, IntegrationMethod method,
                                const std::vector<const StabilityCase*>& cases, const GpuStabilityOptions& options,
                                std::unique_ptr<gpu::ComputeBackend> (*make)(IntegrationMethod, std::string&),
                                const std::string& backend_word) {
  std::string error;
  std::shared_ptr<gpu::ComputeBackend> backend(make(method, error).release());
  if (!backend) return not_run(name, options.max_order, "no " + backend_word + " driver here: " + error);
  const auto start = std::chrono::steady_clock::now();
  auto batch = std::make_shared<gpu::QueryBatch>(backend_word);
  // The polygons must outlive add() only (it packs them); keep them per case anyway.
  std::vector<std::vector<std::array<double, 3>>> polygons;
  polygons.reserve(cases.size());
  auto answers = std::make_shared<Answers>();
  for (const StabilityCase* c : cases) {
    polygons.push_back(as_arrays(c->vertices.empty() ? c->unclipped_vertices : c->vertices));
    std::vector<Answer>& per_order = (*answers)[c->name];
    per_order.resize(options.max_order);
    // Pad to the next SIMD group with empty queries (order 0, no polygon: the shader answers 0).
    while (batch->size() % kSimdGroup != 0) batch->add_packed(gpu::PackedQuery{});
    for (int order = c->min_order; order <= options.max_order; ++order) {
      gpu::QueryInput query;
      query.polygon = polygons.back();
      query.order = order;
      if (c->vertices.empty()) query.normal = std::array<double, 3>{c->horizon_normal->x, c->horizon_normal->y,
                                                                     c->horizon_normal->z};
      if (c->lobe) {
        gpu::QueryInput::Lobe lobe;
        lobe.kind = c->lobe->shape.kind;
        lobe.axis = {c->lobe->axis.x, c->lobe->axis.y, c->lobe->axis.z};
        lobe.exponent = c->lobe->shape.exponent;
        lobe.g = c->lobe->shape.asymmetry;
        query.lobe = lobe;
      }
      Answer& answer = per_order[order - 1];
      answer.index = batch->add(query, answer.error);
    }
  }
  try {
    backend->run(*batch);
  } catch (const std::exception& failure) {
    return not_run(name, options.max_order, backend_word + " dispatch failed: " + std::string(failure.what()));
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  StabilityIntegrator integrator = gpu_column(name, options.max_order);
  char timing[160];
  std::snprintf(timing, sizeof timing, "%zu queries in one dispatch, %.0f s with %.0f s of shader compile",
                batch->size(), seconds, backend->compile_seconds());
  integrator.device = backend->device_description() + "; " + timing;
  if (options.show_progress) std::fprintf(stderr, "stability suite: %s: %s\n", name.c_str(), integrator.device.c_str());
  integrator.evaluate = [batch, answers](const StabilityCase& c, int order, double* values) {
    const auto found = answers->find(c.name);
    if (found == answers->end() || order < 1 || order > int(found->second.size()))
      throw std::logic_error("the GPU column has no query for " + c.name + " at order " + std::to_string(order));
    const Answer& answer = found->second[order - 1];
    if (answer.index < 0) throw InvalidInput(answer.error);
    if (c.lobe) {
      values[0] = batch->lobe_integral(answer.index);
      return true;
    }
    const std::span<const float> basis = batch->basis(answer.index);
    for (int i = 0; i < order * order; ++i) values[i] = basis[i];
    return true;
  };
  return integrator;
}
#endif

}  // namespace

bool is_cpu_driver_column(const StabilityIntegrator& integrator) {
#ifdef SHCLIP_HAVE_GPU_COMPUTE
  return !integrator.device.empty() && gpu::is_cpu_driver(integrator.device);
#else
  (void)integrator;
  return false;
#endif
}

bool is_gpu_column_name(const std::string& name) {
  return name == kGlslOnOpenGlLegendreName || name == kGlslOnVulkanLegendreName || name == kGlslOnOpenGlZhfName ||
         name == kGlslOnVulkanZhfName;
}

bool is_gpu_legendre_column_name(const std::string& name) {
  return name == kGlslOnOpenGlLegendreName || name == kGlslOnVulkanLegendreName;
}

std::vector<StabilityIntegrator> gpu_stability_integrators(const std::vector<StabilityCase>& cases,
                                                           const std::function<bool(const StabilityCase&)>& case_filter,
                                                           const GpuStabilityOptions& options) {
  struct Column {
    const char* name;
    IntegrationMethod method;
    bool opengl;  // else Vulkan
  };
  const Column columns[] = {{kGlslOnOpenGlLegendreName, IntegrationMethod::legendre, true},
                            {kGlslOnVulkanLegendreName, IntegrationMethod::legendre, false},
                            {kGlslOnOpenGlZhfName, IntegrationMethod::zonal_harmonic_factorization, true},
                            {kGlslOnVulkanZhfName, IntegrationMethod::zonal_harmonic_factorization, false}};
  std::vector<StabilityIntegrator> integrators;
  const int max_order = options.max_order;
  if (!options.run) {
    for (const Column& column : columns)
      integrators.push_back(not_run(column.name, max_order, "the GPU columns were not asked for"));
    return integrators;
  }
#ifdef SHCLIP_HAVE_GPU_COMPUTE
  std::vector<const StabilityCase*> selected;
  for (const StabilityCase& c : cases)
    if (!case_filter || case_filter(c)) selected.push_back(&c);
  const std::string not_asked = "not asked for: shclip-stability-table --gpu-backends";
  for (const Column& column : columns) {
    if (!(column.opengl ? options.opengl : options.vulkan)) {
      integrators.push_back(not_run(column.name, max_order, not_asked));
    } else if (column.opengl) {
      integrators.push_back(run_backend(column.name, column.method, selected, options, gpu::make_gl_compute_backend, "gl"));
    } else {
      integrators.push_back(run_backend(column.name, column.method, selected, options, gpu::make_vulkan_backend, "vulkan"));
    }
  }
#else
  (void)cases;
  (void)case_filter;
  const std::string reason = "this build has no GPU backends: host/gpu_compute needs EGL, Vulkan and glslangValidator";
  for (const Column& column : columns) integrators.push_back(not_run(column.name, max_order, reason));
#endif
  return integrators;
}

}  // namespace shclip::testing
