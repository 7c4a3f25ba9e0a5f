#pragma once
// The renderer's SurfaceShader for the static scene with the dynamic object
// in it (renderer.h): the rendered geometry is placeObject(staticScene,
// object), the object's triangles after the static ones.
//   - On the object: its radiance from object_shading, interpolated over its
//     samples, on the side facing the eye. In Hybrid, where the lighting keeps
//     the exact direct light apart (full and field shading), the samples'
//     direct part is replaced by the direct light at the point itself, on its
//     own facet: a faceted object looks faceted, as the path tracer sees it,
//     and its shadows are as sharp as the static surfaces'.
//   - On the static surfaces, by the field mode of the settings:
//       Hybrid    Le + rho / pi (E_direct + E_indirect + Delta E_indirect):
//                 E_direct per point with the object's shadow as the shadow
//                 mode casts it (object_shadows), E_indirect the field's
//                 (FieldShading::smoothIndirectIrradiance);
//       Elements, Lookup  FieldShading's radiance plus the elements' radiance
//                 change, rho / pi (Delta E_direct + Delta E_indirect).
//     The changes are read from ElementChanges per element side and
//     interpolated across elements as the static radiance is
//     (FieldShading::smoothed), so they show no element blocks.
// The `occluders` the renderer passes are not used: the object's shadows
// come from ObjectInfluence, which traces the static scene and the object
// apart.
#include "object/dynamic_object.h"
#include "render/field_shading.h"
#include "object/shading.h"
#include "object/shadows.h"

namespace vlf {

class ObjectShader : public SurfaceShader {
public:
  // Keeps references to all of them, which must outlive it; `changes` are
  // influence.elementChanges() for this placement.
  ObjectShader(const Scene& staticScene, const FieldShading& staticShading, const LightField& field,
               const DynamicObject& object, const ObjectLighting& lighting, const ObjectInfluence& influence,
               const ElementChanges& changes);

  glm::dvec3 radiance(const EmbreeScene& occluders, const SurfacePoint& point, const glm::dvec3& toEye,
                      const ShadingSettings& settings, SampleRandom& random) const override;

private:
  const Scene& scene_;
  const FieldShading& staticShading_;
  const LightField& field_;
  const DynamicObject& object_;
  const ObjectLighting& lighting_;
  const ObjectInfluence& influence_;
  FieldShading::VertexField indirectChange_, radianceChange_;
};

} // namespace vlf
