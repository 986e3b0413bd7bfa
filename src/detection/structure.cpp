#include "lvdot/detection/structure.hpp"

#include <utility>

namespace lvdot {

namespace {

template <class C>
C copied(C config, const StructureConfig& s) {
  config.ground_height = s.ground_height;
  config.roof_height = s.roof_height;
  config.structure_top_margin = s.top_margin;
  config.max_object_size = s.max_object_size;
  config.min_object_height = s.min_object_height;
  config.split = s.split;
  config.group_split = s.group_split;
  return config;
}

}  // namespace

LidarDetectorConfig withStructure(LidarDetectorConfig config, const StructureConfig& structure) {
  return copied(std::move(config), structure);
}

DepthDetectorConfig withStructure(DepthDetectorConfig config, const StructureConfig& structure) {
  return copied(std::move(config), structure);
}

UDepthConfig withStructure(UDepthConfig config, const StructureConfig& structure) {
  return copied(std::move(config), structure);
}

}  // namespace lvdot
