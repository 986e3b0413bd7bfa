#pragma once
// What a camera sees of a vertical cylinder (a person, a pillar): the image box of its
// visible part and the share of it that is visible. Samples cover the silhouette (the side
// between the two tangent lines from the camera, floor to top); a sample is visible when
// nothing else in the scene is nearer along its ray. Occlusion by other solids and by the
// image edge both shrink the box, as a real detector's box of a partly hidden person.
#include <optional>

#include "lvdot/core/box.hpp"
#include "lvdot/core/camera.hpp"
#include "lvdot/core/pose.hpp"
#include "lvdot/sim/scene.hpp"
#include "lvdot/sim/shapes.hpp"

namespace lvdot::sim {

struct Silhouette {
  std::optional<Box2> box;  // the visible part, clipped to the image; none if nothing shows
  double fraction = 0.0;    // of the samples: inside the image and not hidden
};

// `body` need not be in `scene` (a pillar's lower part, say): what counts is that no solid
// of the scene lies in front of its surface.
Silhouette visibleSilhouette(const Scene& scene, const Cylinder& body, const Pose& world_from_cam,
                             const PinholeCamera& camera);

}  // namespace lvdot::sim
