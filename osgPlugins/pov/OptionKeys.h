// SPDX-License-Identifier: MIT
#pragma once

// The osgDB option keys of osgdb_pov, each registered with supportsOption so that
// `osgconv --formats` lists them. Give them as `-O "key=value key=value"`.

namespace osgPov::optionKeys
{
/// `library_path=DIR`: searched for #include (POV-Ray's +L); may repeat.
inline constexpr const char* libraryPath = "library_path";
/// `declare=NAME=VALUE`: a float declared before the scene runs (POV-Ray's Declare=); may repeat.
inline constexpr const char* declare = "declare";
/// `limit=NAME=VALUE`: raises a parse limit (loop_iterations, macro_depth, include_depth,
/// array_elements, parse_seconds); may repeat.
inline constexpr const char* limit = "limit";
/// `image_width=N`, `image_height=N`: what image_width/image_height read (default 320×240).
inline constexpr const char* imageWidth = "image_width";
inline constexpr const char* imageHeight = "image_height";
/// `sphere_segments=N`: tessellation of spheres around the equator (default 96).
inline constexpr const char* sphereSegments = "sphere_segments";
/// `sphere_impostors=on|off`: spheres as ray-cast boxes, exact per pixel (default on), or meshes.
inline constexpr const char* sphereImpostors = "sphere_impostors";
/// `tessellation_tolerance=PX`: how far a curved silhouette may be off, in pixels (0.01).
inline constexpr const char* tessellationTolerance = "tessellation_tolerance";
/// `projection_texels=N`: cube texels per pixel of a fisheye, panoramic ... camera (default 2).
inline constexpr const char* projectionTexels = "projection_texels";
/// `csg_seconds=S`: how long the CSG booleans of one build may take (default 30).
inline constexpr const char* csgSeconds = "csg_seconds";
/// `media_steps=N`: steps of each pixel's march through a media container (default 64).
inline constexpr const char* mediaSteps = "media_steps";
/// `shadows=on|off`: shadow maps for the lights that cast shadows (default on).
inline constexpr const char* shadows = "shadows";
/// `shadow_map_size=N`: the largest edge of one shadow map in texels (default 2048).
inline constexpr const char* shadowMapSize = "shadow_map_size";
/// `shadow_area_samples=N`: area lights with more samples get a coarser grid (default 64).
inline constexpr const char* shadowAreaSamples = "shadow_area_samples";
inline constexpr const char* radiosityProbes = "radiosity_probes";
/// `shadow_area_method=grid|filtered`: how larger area lights are drawn (default grid).
inline constexpr const char* shadowAreaMethod = "shadow_area_method";
} // namespace osgPov::optionKeys
