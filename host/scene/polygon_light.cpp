#include "polygon_light.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "shclip/errors.h"

namespace shclip::host {
namespace {

using glm::dvec2;
using glm::dvec3;

double orientation(dvec2 a, dvec2 b, dvec2 c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// Whether c, known to be collinear with segment ab, lies within ab's bounding box.
bool collinear_point_on_segment(dvec2 a, dvec2 b, dvec2 c) {
  return std::min(a.x, b.x) <= c.x && c.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= c.y &&
         c.y <= std::max(a.y, b.y);
}

// Closed segments ab and cd share a point (touching counts). Orientation values with magnitude
// below collinear_limit are treated as zero.
bool segments_meet(dvec2 a, dvec2 b, dvec2 c, dvec2 d, double collinear_limit) {
  const auto sign = [collinear_limit](double value) {
    return std::abs(value) <= collinear_limit ? 0 : (value > 0 ? 1 : -1);
  };
  const int abc = sign(orientation(a, b, c));
  const int abd = sign(orientation(a, b, d));
  const int cda = sign(orientation(c, d, a));
  const int cdb = sign(orientation(c, d, b));
  if (abc * abd < 0 && cda * cdb < 0) return true;  // a proper crossing
  return (abc == 0 && collinear_point_on_segment(a, b, c)) ||
         (abd == 0 && collinear_point_on_segment(a, b, d)) ||
         (cda == 0 && collinear_point_on_segment(c, d, a)) ||
         (cdb == 0 && collinear_point_on_segment(c, d, b));
}

std::string vector_text(dvec3 v) {
  std::ostringstream text;
  text << "[" << v.x << ", " << v.y << ", " << v.z << "]";
  return text.str();
}

}  // namespace

PolygonLight make_polygon_light(std::string name, std::vector<dvec3> vertices, dvec3 radiance,
                                bool two_sided) {
  const std::size_t count = vertices.size();
  if (count < kMinimumLightVertices || count > kMaximumLightVertices) {
    throw InvalidInput(std::to_string(count) + " vertices (a light needs " +
                       std::to_string(kMinimumLightVertices) + " to " +
                       std::to_string(kMaximumLightVertices) + ")");
  }
  for (std::size_t i = 0; i < count; ++i) {
    if (!std::isfinite(vertices[i].x) || !std::isfinite(vertices[i].y) || !std::isfinite(vertices[i].z)) {
      throw InvalidInput("vertex " + std::to_string(i) + " is not finite: " + vector_text(vertices[i]));
    }
  }
  for (int channel = 0; channel < 3; ++channel) {
    if (!std::isfinite(radiance[channel]) || radiance[channel] < 0.0) {
      throw InvalidInput("radiance " + vector_text(radiance) + " must be finite and >= 0");
    }
  }

  dvec3 centroid(0.0);
  for (const dvec3& v : vertices) centroid += v;
  centroid /= static_cast<double>(count);
  double diameter = 0.0;
  for (std::size_t i = 0; i < count; ++i) {
    for (std::size_t j = i + 1; j < count; ++j) {
      const double distance = glm::length(vertices[i] - vertices[j]);
      diameter = std::max(diameter, distance);
    }
  }
  if (!std::isfinite(diameter)) throw InvalidInput("the vertices are too far apart to be represented");
  for (std::size_t i = 0; i < count; ++i) {
    for (std::size_t j = i + 1; j < count; ++j) {
      if (glm::length(vertices[i] - vertices[j]) <= kCoincidentVertexTolerance * diameter) {
        throw InvalidInput("vertices " + std::to_string(i) + " and " + std::to_string(j) +
                           " coincide (zero-area polygon)");
      }
    }
  }

  // Newell's normal: the area vector sum (1/2) (v_i - c) x (v_{i+1} - c), exact for any planar
  // simple polygon, concave ones included; it points to the side that sees counter-clockwise.
  dvec3 area_vector(0.0);
  for (std::size_t i = 0; i < count; ++i) {
    area_vector += glm::cross(vertices[i] - centroid, vertices[(i + 1) % count] - centroid);
  }
  area_vector *= 0.5;
  const double area = glm::length(area_vector);
  if (!(area > kZeroAreaTolerance * diameter * diameter)) {
    throw InvalidInput("zero area (the vertices are collinear or the polygon folds onto itself)");
  }
  const dvec3 normal = area_vector / area;
  std::size_t farthest = 0;
  double largest_distance = 0.0;
  for (std::size_t i = 0; i < count; ++i) {
    const double distance = std::abs(glm::dot(vertices[i] - centroid, normal));
    if (distance > largest_distance) {
      largest_distance = distance;
      farthest = i;
    }
  }
  if (largest_distance > kPlanarityTolerance * diameter) {
    std::ostringstream text;
    text << "not planar: vertex " << farthest << " is " << largest_distance << " from the polygon's plane ("
         << largest_distance / diameter << " of its diameter; the tolerance is " << kPlanarityTolerance << ")";
    throw InvalidInput(text.str());
  }

  // Simplicity, in the plane: a frame (tangent, bitangent) with tangent x bitangent = normal.
  const dvec3 helper = std::abs(normal.x) < 0.9 ? dvec3(1, 0, 0) : dvec3(0, 1, 0);
  const dvec3 tangent = glm::normalize(glm::cross(helper, normal));
  const dvec3 bitangent = glm::cross(normal, tangent);
  std::vector<dvec2> planar(count);
  for (std::size_t i = 0; i < count; ++i) {
    planar[i] = dvec2(glm::dot(vertices[i] - centroid, tangent), glm::dot(vertices[i] - centroid, bitangent));
  }
  const double collinear_limit = kCollinearTolerance * diameter * diameter;
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t next = (i + 1) % count;
    // Consecutive edges share vertex `next`; they overlap only if the second doubles back.
    const std::size_t after = (next + 1) % count;
    const dvec2 incoming = planar[next] - planar[i];
    const dvec2 outgoing = planar[after] - planar[next];
    if (std::abs(incoming.x * outgoing.y - incoming.y * outgoing.x) <= collinear_limit &&
        glm::dot(incoming, outgoing) < 0.0) {
      throw InvalidInput("self-intersecting: edges " + std::to_string(i) + " and " +
                         std::to_string(next) + " fold back onto each other at vertex " +
                         std::to_string(next));
    }
    for (std::size_t j = i + 2; j < count; ++j) {
      if ((j + 1) % count == i) continue;  // edge j ends at vertex i: consecutive with edge i
      if (segments_meet(planar[i], planar[next], planar[j], planar[(j + 1) % count], collinear_limit)) {
        throw InvalidInput("self-intersecting: edge " + std::to_string(i) + " (vertices " +
                           std::to_string(i) + "-" + std::to_string(next) + ") meets edge " +
                           std::to_string(j) + " (vertices " + std::to_string(j) + "-" +
                           std::to_string((j + 1) % count) + ")");
      }
    }
  }

  PolygonLight light;
  light.name = std::move(name);
  light.vertices = std::move(vertices);
  light.radiance = radiance;
  light.two_sided = two_sided;
  light.front_normal = normal;
  light.centroid = centroid;
  light.area = area;
  return light;
}

}  // namespace shclip::host
