#pragma once
// Renderer: off-screen OpenGL (OSMesa, llvmpipe) images of the simulated
// scene: robot camera frames (RGB, then CameraModel and RgbToYuvPlanar for the
// wire), ground-truth colour-class images, and overview pictures in the render
// modes of the UChile1 2005 technical report §6.4 item 5.
//
// Frames (docs/frames.md): F the field (origin at the centre spot, +x toward
// the sky-blue goal, +z up); L a link; G a visual's geometry (X_LG in the
// Description); C a camera, optical: +z out of the lens, +x right, +y down.
//
// Projection: an ideal pinhole with the principal point at the image centre,
//   u = W/2 + fx x_C / z_C,  fx = (W/2) / tan(horizontal_fov / 2),
//   v = H/2 + fy y_C / z_C,  fy = (H/2) / tan(vertical_fov / 2),
// in pixel units where pixel (i, j) covers [i, i+1) x [j, j+1), so its centre
// is at (i + 0.5, j + 0.5). Row 0 of an image is the top row.
//
// Geometry: boxes (faces gridded: RendererOptions::box_cell for wireframe and
// points, solid_box_cell otherwise), spheres and cylinders are tessellated here; meshes (OBJ,
// anything assimp reads) are loaded with their normals (generated if absent) and scaled by
// mesh_scale. Each geometry is tessellated or read once and shared by every body. Colour comes from
// Visual::rgba (a mesh's own material colours are ignored). AddBody merges each link's visuals into
// one vertex and one index buffer (OpenGL 1.5 buffer objects, X_LG and colours baked in), so a
// frame costs one draw call per visible link; a link whose visuals lie apart (the field's goals
// and beacons) gets one per group of visuals within 0.3 m, each culled on its own. Closed surfaces
// (primitives, and meshes found watertight and wound outward at load) have their back faces culled;
// open meshes are drawn two-sided. Links whose bounding sphere lies outside the camera's view are
// skipped (frustum culling). Links that span fewer than RendererOptions::coarse_link_px pixels are
// drawn with each mesh replaced by a box of the same projected areas (level of detail), in camera
// and class images alike: far robots keep their pixel count and class to a pixel or two (test
// CoarseLinks.*); primitives (the ball) are always drawn in full.
//
// Lighting (solid mode): global ambient + one directional light, no specular,
// so a surface of colour c facing the light shows c * (ambient + diffuse * cos).
// Background (beyond the carpet): RendererOptions::background_rgb, dark grey.
//
// Team jackets: in a body added with a tint, every visual whose material is
// "robot_body" has its rgba multiplied by the tint (give robot_body a near-white
// colour in the URDF to show the team colour clearly), and its colour class
// becomes kRed if the tint's red component is at least its blue one, else kBlue.
//
// Threads: a Renderer owns one OSMesa context; create it and call every method
// on one thread. Several Renderers may live on one thread (each call makes its
// own context current). Destroy Renderers before main returns, not as statics:
// Mesa's exit handlers may already have run then.
//
// Errors: set-up (the constructor, AddBody) throws std::runtime_error when
// OSMesa fails or a mesh cannot be read, naming the file. Per-frame calls throw
// std::invalid_argument only for programming errors (unknown body, wrong
// number of poses, a camera spec without a size or field of view).
// Allocation per frame: none once images and the framebuffer have their size
// (the framebuffer grows to the largest camera rendered so far); checked by
// test/render_allocation_test.cc.
//
// Use in the simulator (set-up, then per robot camera frame):
//   Renderer renderer;                                    // one per thread
//   renderer.AddBody(BuildFieldDescription(field), "field");
//   BodyId ball = renderer.AddBody(BuildBallDescription(field), "ball");
//   BodyId blue1 = renderer.AddBody(LoadUrdf(".../ers7.urdf"), "blue1", kBlueTint);
//   CameraModel camera_model(LoadParams<CameraModelParams>(config, "camera_model", &origins));
//   std::mt19937_64 rng(seed);                            // one seeded generator per camera
//   per frame:
//     renderer.SetLinkPoses(ball, {X_FBall});             // from physics, every body that moved
//     renderer.SetLinkPoses(blue1, X_FL);                 // one X_FL per link, Description order
//     renderer.SetVisible(blue1, false);                  // optional: its own body out of its view
//     renderer.RenderCamera(X_FC, model.camera, &rgb);    // X_FC = X_FL[camera link]
//     camera_model.Apply(&rgb, rng);
//     RgbToYuvPlanar(rgb, &frame);                        // utime, joints, exposure: yours
//     renderer.RenderClasses(X_FC, model.camera, &classes);  // when ground truth is wanted

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/robot_model.h"
#include "uchilsim/model/description.h"
#include "uchilsim/render/image.h"

namespace uchile::sim {

/// The render modes of the overview camera (report §6.4 item 5).
enum class RenderMode {
  kSolid,          ///< filled and lit
  kWireframe,      ///< triangle edges, unlit
  kBoundingBoxes,  ///< each visual's box in its geometry frame, unlit edges
  kPoints,         ///< triangle vertices as 2 px points, unlit
};
/// "solid", "wireframe", "bounding_boxes", "points"; throws std::invalid_argument otherwise.
RenderMode RenderModeFromName(const std::string& name);

struct RendererOptions {
  int width_px = 208;  ///< initial framebuffer size; grows when a larger camera is rendered
  int height_px = 160;
  Eigen::Vector3d toward_light_F{0.25, 0.35, 1.0};   ///< direction toward the light (any length)
  double ambient = 0.55;                             ///< global ambient intensity, 0..1
  double diffuse = 0.45;                             ///< directional light intensity, 0..1
  Eigen::Vector3d background_rgb{0.25, 0.25, 0.25};  ///< 0..1, neutral dark grey
  double near_clip = 0.005;                          ///< [m]
  double far_clip = 100.0;                           ///< [m]
  int sphere_slices = 32, sphere_stacks = 16;        ///< tessellation
  int cylinder_slices = 32;
  /// [m] box faces are grids of cells at most this long (wireframe, points)
  double box_cell = 0.25;
  /// [m] the same in the lit and class passes: coarser, since every triangle
  /// costs llvmpipe time (the 0.25 m carpet grid was half of a field frame);
  /// not unbounded, since much larger triangles moved edge pixels of class
  /// images with the framebuffer size (seen with 4 m cells).
  double solid_box_cell = 1.0;
  /// Robot and overview camera images (not class images) are rendered at this
  /// many times the resolution and box-filtered down (anti-aliasing of thin,
  /// distant lines); 1 renders at the camera's resolution.
  int supersampling = 1;
  /// [px] A link whose bounding sphere spans fewer image pixels than this is
  /// drawn coarse in robot camera and class images: each mesh as a box of the
  /// same projected areas (12 triangles instead of ~100). llvmpipe pays about
  /// 80 ns a triangle however small, while at 8 px (an ERS-7 past ~2.5 m is
  /// nearly all coarse) the box moves a robot's outline by a pixel or two.
  /// 0 draws everything in full.
  double coarse_link_px = 8;
};

struct BodyId {
  int index = -1;
  bool operator==(const BodyId&) const = default;
};

class Renderer {
 public:
  explicit Renderer(const RendererOptions& options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Uploads the visuals of every link of `description` (set-up; allocates).
  /// Its links start at the identity pose, visible. `instance_name` must be
  /// unique ("blue1", "ball", "field").
  BodyId AddBody(const Description& description, const std::string& instance_name,
                 std::optional<Eigen::Vector4d> tint = std::nullopt);
  /// One pose per link, in Description::links order: X_FL, link L in F.
  void SetLinkPoses(BodyId body, const std::vector<Eigen::Isometry3d>& X_FL);
  /// A hidden body is not drawn (e.g. a robot's own head in its camera).
  void SetVisible(BodyId body, bool visible);
  /// The body added under `instance_name`, or nullopt.
  std::optional<BodyId> FindBody(const std::string& instance_name) const;

  /// Renders the scene seen from camera C at X_FC with the spec's size and
  /// fields of view into `image` (resized to the spec).
  void RenderCamera(const Eigen::Isometry3d& X_FC, const CameraSpec& camera, RgbImage* image,
                    RenderMode mode = RenderMode::kSolid);
  /// Ground truth: each pixel the ColorClass of the visual seen there (flat,
  /// unlit, no camera model); kBackground (0) where nothing is.
  void RenderClasses(const Eigen::Isometry3d& X_FC, const CameraSpec& camera, ClassImage* image);
  /// Clears to the background and reads the image back, drawing nothing: the
  /// fixed cost of a frame (the benchmark's baseline).
  void RenderClearOnly(const CameraSpec& camera, RgbImage* image);

  struct Stats {
    long triangles = 0;       ///< uploaded so far (shared geometry counted once)
    int geometries = 0;       ///< distinct geometries uploaded
    int open_geometries = 0;  ///< of which open meshes (drawn two-sided, not culled)
    int links_drawn = 0;      ///< by the last Render* call, after frustum culling
    int links_culled = 0;     ///< skipped by it: their bounding sphere is outside the view
    int links_coarse = 0;     ///< of links_drawn, drawn coarse (RendererOptions::coarse_link_px)
  };
  Stats GetStats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// A free camera for overview pictures: `width_px` x `height_px`, square
/// pixels, the vertical field of view following from the aspect ratio.
CameraSpec OverviewCamera(int width_px, int height_px, double horizontal_fov);

/// The pose X_FC of an optical camera at p_FEye looking at p_FTarget, with
/// image "up" (-y_C) toward `up_F` as far as possible.
Eigen::Isometry3d LookAt(const Eigen::Vector3d& p_FEye, const Eigen::Vector3d& p_FTarget,
                         const Eigen::Vector3d& up_F = Eigen::Vector3d::UnitZ());

}  // namespace uchile::sim
