#include "uchilsim/render/renderer.h"

#include <GL/osmesa.h>

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <array>
#include <assimp/Importer.hpp>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace uchile::sim {
namespace {

// Triangles in geometry frame G: 9 floats of positions and 9 of normals each.
struct TriangleSoup {
  std::vector<float> positions;
  std::vector<float> normals;
  Eigen::Vector3d min = Eigen::Vector3d::Constant(1e300);
  Eigen::Vector3d max = Eigen::Vector3d::Constant(-1e300);

  void Vertex(const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
    for (int i = 0; i < 3; ++i) {
      positions.push_back(static_cast<float>(p[i]));
      normals.push_back(static_cast<float>(n[i]));
    }
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  // A flat triangle, counter-clockwise seen from outside.
  void Flat(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
    const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
    Vertex(a, n);
    Vertex(b, n);
    Vertex(c, n);
  }
  std::size_t size() const { return positions.size() / 9; }
};

// Each face is a grid of cells no longer than `cell` along either side, so that
// wireframe and point modes show large surfaces (the carpet) as surfaces; the
// grids of two faces agree along their shared edge (no T-junctions).
TriangleSoup TessellateBox(const Eigen::Vector3d& size, double cell) {
  TriangleSoup soup;
  const Eigen::Vector3d h = size / 2;
  std::array<int, 3> cells{};
  for (int i = 0; i < 3; ++i) cells[static_cast<std::size_t>(i)] = std::max(1, static_cast<int>(std::ceil(size[i] / cell - 1e-9)));
  // For each axis and side: a face with outward normal +-e_axis.
  for (int axis = 0; axis < 3; ++axis) {
    for (double side : {-1.0, 1.0}) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      const int nu = cells[static_cast<std::size_t>(u)], nv = cells[static_cast<std::size_t>(v)];
      auto corner = [&](int iu, int iv) {
        Eigen::Vector3d p;
        p[axis] = side * h[axis];
        p[u] = -h[u] + size[u] * iu / nu;
        p[v] = -h[v] + size[v] * iv / nv;
        return p;
      };
      for (int iu = 0; iu < nu; ++iu) {
        for (int iv = 0; iv < nv; ++iv) {
          const Eigen::Vector3d a = corner(iu, iv), b = corner(iu + 1, iv), c = corner(iu + 1, iv + 1),
                                d = corner(iu, iv + 1);
          // e_u x e_v = e_axis: counter-clockwise in (u, v) faces +axis.
          if (side > 0) {
            soup.Flat(a, b, c);
            soup.Flat(a, c, d);
          } else {
            soup.Flat(a, c, b);
            soup.Flat(a, d, c);
          }
        }
      }
    }
  }
  return soup;
}

TriangleSoup TessellateSphere(double r, int slices, int stacks) {
  TriangleSoup soup;
  auto point = [&](int i, int j) {  // i around z, j from the south pole
    const double theta = std::numbers::pi * j / stacks - std::numbers::pi / 2;
    const double phi = 2 * std::numbers::pi * i / slices;
    return Eigen::Vector3d(std::cos(theta) * std::cos(phi), std::cos(theta) * std::sin(phi), std::sin(theta));
  };
  for (int j = 0; j < stacks; ++j) {
    for (int i = 0; i < slices; ++i) {
      const Eigen::Vector3d a = point(i, j), b = point(i + 1, j), c = point(i + 1, j + 1), d = point(i, j + 1);
      if (j > 0) {
        soup.Vertex(r * a, a);
        soup.Vertex(r * b, b);
        soup.Vertex(r * c, c);
      }
      if (j < stacks - 1) {
        soup.Vertex(r * a, a);
        soup.Vertex(r * c, c);
        soup.Vertex(r * d, d);
      }
    }
  }
  return soup;
}

TriangleSoup TessellateCylinder(double r, double length, int slices) {
  TriangleSoup soup;
  const double h = length / 2;
  for (int i = 0; i < slices; ++i) {
    const double a0 = 2 * std::numbers::pi * i / slices, a1 = 2 * std::numbers::pi * (i + 1) / slices;
    const Eigen::Vector3d n0(std::cos(a0), std::sin(a0), 0), n1(std::cos(a1), std::sin(a1), 0);
    const Eigen::Vector3d b0 = r * n0 - Eigen::Vector3d(0, 0, h), b1 = r * n1 - Eigen::Vector3d(0, 0, h);
    const Eigen::Vector3d t0 = r * n0 + Eigen::Vector3d(0, 0, h), t1 = r * n1 + Eigen::Vector3d(0, 0, h);
    soup.Vertex(b0, n0);
    soup.Vertex(b1, n1);
    soup.Vertex(t1, n1);
    soup.Vertex(b0, n0);
    soup.Vertex(t1, n1);
    soup.Vertex(t0, n0);
    soup.Flat(Eigen::Vector3d(0, 0, h), t0, t1);   // top cap, +z
    soup.Flat(Eigen::Vector3d(0, 0, -h), b1, b0);  // bottom cap, -z
  }
  return soup;
}

TriangleSoup LoadMesh(const std::string& file, const Eigen::Vector3d& scale) {
  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(file, aiProcess_Triangulate | aiProcess_GenSmoothNormals | aiProcess_JoinIdenticalVertices |
                                  aiProcess_PreTransformVertices | aiProcess_SortByPType);
  if (scene == nullptr) {
    throw std::runtime_error(file + ": cannot read the mesh: " + importer.GetErrorString());
  }
  TriangleSoup soup;
  const bool mirrored = scale.prod() < 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines
      for (int k = 0; k < 3; ++k) {
        const unsigned index = face.mIndices[mirrored ? 2 - k : k];
        const aiVector3D& p = mesh->mVertices[index];
        Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
        if (mesh->HasNormals()) {
          const aiVector3D& a = mesh->mNormals[index];
          // Normals transform by the inverse transpose of the scale.
          n = Eigen::Vector3d(a.x / scale.x(), a.y / scale.y(), a.z / scale.z());
          n = n.norm() > 0 ? n.normalized() : Eigen::Vector3d::UnitZ();
        }
        soup.Vertex(Eigen::Vector3d(p.x, p.y, p.z).cwiseProduct(scale), n);
      }
    }
  }
  if (soup.size() == 0) throw std::runtime_error(file + ": the mesh has no triangles");
  return soup;
}

std::string GeometryKey(const Geometry& g) {
  std::ostringstream key;
  key.precision(17);
  switch (g.type) {
    case Geometry::Type::kBox:
      key << "box " << g.box_size.x() << ' ' << g.box_size.y() << ' ' << g.box_size.z();
      break;
    case Geometry::Type::kSphere:
      key << "sphere " << g.radius;
      break;
    case Geometry::Type::kCylinder:
      key << "cylinder " << g.radius << ' ' << g.length;
      break;
    case Geometry::Type::kMesh:
      key << "mesh " << g.mesh_file << ' ' << g.mesh_scale.x() << ' ' << g.mesh_scale.y() << ' '
          << g.mesh_scale.z();
      break;
  }
  return key.str();
}

GLdouble* Data(Eigen::Matrix4d& m) { return m.data(); }

}  // namespace

RenderMode RenderModeFromName(const std::string& name) {
  if (name == "solid") return RenderMode::kSolid;
  if (name == "wireframe") return RenderMode::kWireframe;
  if (name == "bounding_boxes") return RenderMode::kBoundingBoxes;
  if (name == "points") return RenderMode::kPoints;
  throw std::invalid_argument("render mode '" + name + "': expected solid, wireframe, bounding_boxes or points");
}

struct Renderer::Impl {
  // One geometry's display lists, shared by every visual that uses it.
  struct GeometryLists {
    GLuint triangles = 0;  // GL_TRIANGLES with normals
    GLuint box_edges = 0;  // the 12 edges of its bounding box in G
    long triangle_count = 0;
    Eigen::Vector3d min_G = Eigen::Vector3d::Zero(), max_G = Eigen::Vector3d::Zero();  // its bounding box
  };
  // The display lists of one link: visuals grouped into closed primitives
  // (back faces culled in solid passes) and meshes (never culled: the AIBO
  // meshes are not watertight), each in lit colours and in class colours.
  struct LinkLists {
    GLuint solid_closed = 0, solid_open = 0, class_closed = 0, class_open = 0, boxes = 0;
    // A sphere around all of the link's visuals, to skip links outside the view.
    Eigen::Vector3d center_L = Eigen::Vector3d::Zero();
    double radius = -1;  // negative: nothing to draw
  };
  struct Body {
    std::string name;
    std::vector<LinkLists> links;
    std::vector<Eigen::Isometry3d> X_FL;
    bool visible = true;
  };
  enum class Pass { kLit, kClasses, kWireframe, kPoints, kBoxes };

  RendererOptions options;
  OSMesaContext context = nullptr;
  std::vector<std::uint8_t> buffer;  // the OSMesa colour buffer, RGBA, bottom row first
  int buffer_width = 0, buffer_height = 0;
  std::map<std::string, GeometryLists> geometries;
  std::vector<Body> bodies;
  std::vector<GLuint> lists;  // every list made, for the destructor
  std::vector<std::uint8_t> samples;  // supersampled RGB before the box filter
  long triangles = 0;

  explicit Impl(const RendererOptions& o) : options(o) {
    if (options.width_px <= 0 || options.height_px <= 0) {
      throw std::runtime_error("Renderer: framebuffer size must be positive");
    }
    if (options.supersampling < 1 || options.supersampling > 4) {
      throw std::runtime_error("Renderer: supersampling must be 1 to 4, got " + std::to_string(options.supersampling));
    }
    if (!(options.box_cell > 0)) throw std::runtime_error("Renderer: box_cell must be positive");
    context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    if (context == nullptr) throw std::runtime_error("Renderer: OSMesaCreateContextExt failed");
    Bind(options.width_px, options.height_px);
    SetUpState();
  }

  ~Impl() {
    if (context == nullptr) return;
    MakeCurrent();
    for (GLuint list : lists) glDeleteLists(list, 1);
    OSMesaDestroyContext(context);
  }

  // Makes the context current on a buffer of at least w x h.
  void Bind(int w, int h) {
    if (w > buffer_width || h > buffer_height) {
      buffer_width = std::max(w, buffer_width);
      buffer_height = std::max(h, buffer_height);
      buffer.assign(static_cast<std::size_t>(buffer_width) * static_cast<std::size_t>(buffer_height) * 4, 0);
      if (!OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, buffer_width, buffer_height)) {
        throw std::runtime_error("Renderer: OSMesaMakeCurrent failed");
      }
    } else {
      MakeCurrent();
    }
  }

  void MakeCurrent() {
    if (OSMesaGetCurrentContext() != context) {
      OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, buffer_width, buffer_height);
    }
  }

  void SetUpState() {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_DITHER);
    glDisable(GL_BLEND);
    glEnable(GL_SCISSOR_TEST);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    const GLfloat a = static_cast<GLfloat>(options.ambient), d = static_cast<GLfloat>(options.diffuse);
    const GLfloat ambient[4] = {a, a, a, 1}, diffuse[4] = {d, d, d, 1}, none[4] = {0, 0, 0, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);  // open meshes are lit from both sides
    glLightfv(GL_LIGHT0, GL_AMBIENT, none);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
    glLightfv(GL_LIGHT0, GL_SPECULAR, none);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, none);
    glEnable(GL_LIGHT0);
  }

  GLuint NewList() {
    const GLuint list = glGenLists(1);
    if (list == 0) throw std::runtime_error("Renderer: glGenLists failed (out of memory?)");
    lists.push_back(list);
    return list;
  }

  const GeometryLists& Upload(const Geometry& g) {
    const std::string key = GeometryKey(g);
    if (auto it = geometries.find(key); it != geometries.end()) return it->second;
    TriangleSoup soup;
    switch (g.type) {
      case Geometry::Type::kBox: soup = TessellateBox(g.box_size, options.box_cell); break;
      case Geometry::Type::kSphere: soup = TessellateSphere(g.radius, options.sphere_slices, options.sphere_stacks); break;
      case Geometry::Type::kCylinder: soup = TessellateCylinder(g.radius, g.length, options.cylinder_slices); break;
      case Geometry::Type::kMesh: soup = LoadMesh(g.mesh_file, g.mesh_scale); break;
    }
    GeometryLists out;
    out.min_G = soup.min;
    out.max_G = soup.max;
    out.triangle_count = static_cast<long>(soup.size());
    triangles += out.triangle_count;
    out.triangles = NewList();
    glNewList(out.triangles, GL_COMPILE);
    glBegin(GL_TRIANGLES);
    for (std::size_t i = 0; i < soup.positions.size(); i += 3) {
      glNormal3fv(&soup.normals[i]);
      glVertex3fv(&soup.positions[i]);
    }
    glEnd();
    glEndList();
    out.box_edges = NewList();
    glNewList(out.box_edges, GL_COMPILE);
    glBegin(GL_LINES);
    const Eigen::Vector3d& lo = soup.min;
    const Eigen::Vector3d& hi = soup.max;
    auto corner = [&](int bits) {
      return Eigen::Vector3d((bits & 1) ? hi.x() : lo.x(), (bits & 2) ? hi.y() : lo.y(), (bits & 4) ? hi.z() : lo.z());
    };
    for (int a = 0; a < 8; ++a) {
      for (int bit : {1, 2, 4}) {
        if (a & bit) continue;
        const Eigen::Vector3d p = corner(a), q = corner(a | bit);
        glVertex3d(p.x(), p.y(), p.z());
        glVertex3d(q.x(), q.y(), q.z());
      }
    }
    glEnd();
    glEndList();
    return geometries.emplace(key, out).first->second;
  }

  // A list drawing `visuals` (with their X_LG) in the given colours.
  template <typename ColourOf>
  GLuint LinkList(const std::vector<const Visual*>& visuals, ColourOf colour_of, bool edges) {
    if (visuals.empty()) return 0;
    const GLuint list = NewList();
    glNewList(list, GL_COMPILE);
    for (const Visual* v : visuals) {
      const GeometryLists& g = geometries.at(GeometryKey(v->geometry));
      colour_of(*v);
      Eigen::Matrix4d X_LG = v->X_LG.matrix();
      glPushMatrix();
      glMultMatrixd(Data(X_LG));
      glCallList(edges ? g.box_edges : g.triangles);
      glPopMatrix();
    }
    glEndList();
    return list;
  }

  // The bounding sphere of a link's visuals: around the centre of their boxes' centres.
  void BoundVisuals(const std::vector<const Visual*>& visuals, LinkLists* link) {
    if (visuals.empty()) return;
    std::vector<std::pair<Eigen::Vector3d, double>> spheres;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const Visual* v : visuals) {
      const GeometryLists& g = geometries.at(GeometryKey(v->geometry));
      spheres.emplace_back(v->X_LG * ((g.min_G + g.max_G) / 2), (g.max_G - g.min_G).norm() / 2);
      sum += spheres.back().first;
    }
    link->center_L = sum / static_cast<double>(spheres.size());
    link->radius = 0;
    for (const auto& [center, radius] : spheres) {
      link->radius = std::max(link->radius, (center - link->center_L).norm() + radius);
    }
  }

  // False when the sphere (centre p_C in the camera frame) lies wholly outside
  // the view frustum: the link need not be drawn at all (llvmpipe would clip
  // every one of its triangles, at a cost).
  static bool MayBeVisible(const Eigen::Vector3d& p_C, double radius, double tan_h, double tan_v, double near) {
    if (p_C.z() + radius < near) return false;
    const double kh = 1 / std::sqrt(1 + tan_h * tan_h), kv = 1 / std::sqrt(1 + tan_v * tan_v);
    if ((std::abs(p_C.x()) - tan_h * p_C.z()) * kh > radius) return false;
    if ((std::abs(p_C.y()) - tan_v * p_C.z()) * kv > radius) return false;
    return true;
  }

  BodyId AddBody(const Description& description, const std::string& instance_name,
                 const std::optional<Eigen::Vector4d>& tint) {
    for (const Body& body : bodies) {
      if (body.name == instance_name) {
        throw std::invalid_argument("Renderer::AddBody: a body named '" + instance_name + "' exists already");
      }
    }
    MakeCurrent();
    Body body;
    body.name = instance_name;
    body.X_FL.assign(description.links.size(), Eigen::Isometry3d::Identity());
    // Each visual as drawn in this body: the tint applied.
    std::vector<std::vector<Visual>> painted(description.links.size());
    for (std::size_t l = 0; l < description.links.size(); ++l) {
      for (Visual v : description.links[l].visuals) {
        Upload(v.geometry);
        if (tint && v.material == "robot_body") {
          v.rgba = v.rgba.cwiseProduct(*tint);
          v.color_class = (*tint)[0] >= (*tint)[2] ? ColorClass::kRed : ColorClass::kBlue;
        }
        painted[l].push_back(std::move(v));
      }
    }
    auto lit = [](const Visual& v) { glColor4d(v.rgba[0], v.rgba[1], v.rgba[2], v.rgba[3]); };
    auto flat = [](const Visual& v) { glColor3ub(static_cast<GLubyte>(v.color_class), 0, 0); };
    for (const std::vector<Visual>& visuals : painted) {
      std::vector<const Visual*> closed, open, all;
      for (const Visual& v : visuals) {
        (v.geometry.type == Geometry::Type::kMesh ? open : closed).push_back(&v);
        all.push_back(&v);
      }
      LinkLists link;
      BoundVisuals(all, &link);
      link.solid_closed = LinkList(closed, lit, false);
      link.solid_open = LinkList(open, lit, false);
      link.class_closed = LinkList(closed, flat, false);
      link.class_open = LinkList(open, flat, false);
      link.boxes = LinkList(all, lit, true);
      body.links.push_back(link);
    }
    bodies.push_back(std::move(body));
    return BodyId{static_cast<int>(bodies.size()) - 1};
  }

  Body& At(BodyId id) {
    if (id.index < 0 || id.index >= static_cast<int>(bodies.size())) {
      throw std::invalid_argument("Renderer: unknown body id " + std::to_string(id.index));
    }
    return bodies[static_cast<std::size_t>(id.index)];
  }

  static void CheckCamera(const CameraSpec& camera) {
    if (camera.width_px <= 0 || camera.height_px <= 0 || !(camera.horizontal_fov > 0) ||
        !(camera.horizontal_fov < std::numbers::pi) || !(camera.vertical_fov > 0) ||
        !(camera.vertical_fov < std::numbers::pi)) {
      throw std::invalid_argument("Renderer: the camera spec needs a positive size and fields of view in (0, pi)");
    }
  }

  // Binds, sets the viewport and clears to `clear`.
  void Begin(const CameraSpec& camera, const Eigen::Vector3d& clear) {
    Bind(camera.width_px, camera.height_px);
    glViewport(0, 0, camera.width_px, camera.height_px);
    glScissor(0, 0, camera.width_px, camera.height_px);
    glClearColor(static_cast<GLfloat>(clear[0]), static_cast<GLfloat>(clear[1]), static_cast<GLfloat>(clear[2]), 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }

  void Draw(const Eigen::Isometry3d& X_FC, const CameraSpec& camera, Pass pass) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    const double n = options.near_clip;
    const double tx = n * std::tan(camera.horizontal_fov / 2), ty = n * std::tan(camera.vertical_fov / 2);
    glFrustum(-tx, tx, -ty, ty, n, options.far_clip);
    // OpenGL eye frame E: +x right, +y up, -z forward; C: +x right, +y down, +z forward.
    glMatrixMode(GL_MODELVIEW);
    Eigen::Isometry3d X_EC = Eigen::Isometry3d::Identity();
    X_EC.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();
    Eigen::Matrix4d X_EF = (X_EC * X_FC.inverse()).matrix();
    glLoadMatrixd(Data(X_EF));

    const bool lit = pass == Pass::kLit;
    if (lit) {
      glEnable(GL_LIGHTING);
      const Eigen::Vector3d l = options.toward_light_F.normalized();
      const GLfloat position[4] = {static_cast<GLfloat>(l.x()), static_cast<GLfloat>(l.y()),
                                   static_cast<GLfloat>(l.z()), 0};  // w = 0: directional, set in F
      glLightfv(GL_LIGHT0, GL_POSITION, position);
      glShadeModel(GL_SMOOTH);
    } else {
      glDisable(GL_LIGHTING);
      glShadeModel(GL_FLAT);
    }
    glPolygonMode(GL_FRONT_AND_BACK, pass == Pass::kWireframe ? GL_LINE : pass == Pass::kPoints ? GL_POINT : GL_FILL);
    const bool cull = pass == Pass::kLit || pass == Pass::kClasses;
    const Eigen::Isometry3d X_CF = X_FC.inverse();
    const double tan_h = std::tan(camera.horizontal_fov / 2), tan_v = std::tan(camera.vertical_fov / 2);

    for (const Body& body : bodies) {
      if (!body.visible) continue;
      for (std::size_t l = 0; l < body.links.size(); ++l) {
        const LinkLists& link = body.links[l];
        if (link.radius < 0 ||
            !MayBeVisible(X_CF * (body.X_FL[l] * link.center_L), link.radius, tan_h, tan_v, n)) {
          continue;
        }
        Eigen::Matrix4d X_FL = body.X_FL[l].matrix();
        glPushMatrix();
        glMultMatrixd(Data(X_FL));
        if (pass == Pass::kBoxes) {
          if (link.boxes) glCallList(link.boxes);
        } else {
          const GLuint closed = pass == Pass::kClasses ? link.class_closed : link.solid_closed;
          const GLuint open = pass == Pass::kClasses ? link.class_open : link.solid_open;
          if (closed) {
            if (cull) glEnable(GL_CULL_FACE);
            glCallList(closed);
            glDisable(GL_CULL_FACE);
          }
          if (open) glCallList(open);
        }
        glPopMatrix();
      }
    }
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  }

  // Reads the bottom-left w x h of the framebuffer into `out` (top row first).
  static void ReadBack(int w, int h, GLenum format, std::size_t channels, std::uint8_t* out) {
    glReadPixels(0, 0, w, h, format, GL_UNSIGNED_BYTE, out);
    const std::size_t row = static_cast<std::size_t>(w) * channels;
    for (int y = 0; y < h / 2; ++y) {
      std::swap_ranges(out + static_cast<std::size_t>(y) * row, out + static_cast<std::size_t>(y + 1) * row,
                       out + static_cast<std::size_t>(h - 1 - y) * row);
    }
  }
};

Renderer::Renderer(const RendererOptions& options) : impl_(std::make_unique<Impl>(options)) {}
Renderer::~Renderer() = default;

BodyId Renderer::AddBody(const Description& description, const std::string& instance_name,
                         std::optional<Eigen::Vector4d> tint) {
  return impl_->AddBody(description, instance_name, tint);
}

void Renderer::SetLinkPoses(BodyId body, const std::vector<Eigen::Isometry3d>& X_FL) {
  Impl::Body& b = impl_->At(body);
  if (X_FL.size() != b.X_FL.size()) {
    throw std::invalid_argument("Renderer::SetLinkPoses(" + b.name + "): " + std::to_string(X_FL.size()) +
                                " poses for " + std::to_string(b.X_FL.size()) + " links");
  }
  std::copy(X_FL.begin(), X_FL.end(), b.X_FL.begin());
}

void Renderer::SetVisible(BodyId body, bool visible) { impl_->At(body).visible = visible; }

std::optional<BodyId> Renderer::FindBody(const std::string& instance_name) const {
  for (std::size_t i = 0; i < impl_->bodies.size(); ++i) {
    if (impl_->bodies[i].name == instance_name) return BodyId{static_cast<int>(i)};
  }
  return std::nullopt;
}

void Renderer::RenderCamera(const Eigen::Isometry3d& X_FC, const CameraSpec& camera, RgbImage* image,
                            RenderMode mode) {
  Impl::CheckCamera(camera);
  const int s = impl_->options.supersampling;
  CameraSpec rendered = camera;  // same fields of view, s times the pixels
  rendered.width_px *= s;
  rendered.height_px *= s;
  impl_->Begin(rendered, impl_->options.background_rgb);
  using Pass = Impl::Pass;
  const Pass pass = mode == RenderMode::kSolid       ? Pass::kLit
                    : mode == RenderMode::kWireframe ? Pass::kWireframe
                    : mode == RenderMode::kPoints    ? Pass::kPoints
                                                     : Pass::kBoxes;
  glLineWidth(static_cast<GLfloat>(s));
  glPointSize(static_cast<GLfloat>(2 * s));
  impl_->Draw(X_FC, rendered, pass);
  image->Resize(camera.width_px, camera.height_px);
  if (s == 1) {
    Impl::ReadBack(camera.width_px, camera.height_px, GL_RGB, 3, image->pixels.data());
    return;
  }
  // Box filter of s x s samples per pixel, rounded to nearest.
  std::vector<std::uint8_t>& samples = impl_->samples;
  samples.resize(static_cast<std::size_t>(rendered.width_px) * static_cast<std::size_t>(rendered.height_px) * 3);
  Impl::ReadBack(rendered.width_px, rendered.height_px, GL_RGB, 3, samples.data());
  const auto big_row = static_cast<std::size_t>(rendered.width_px) * 3;
  const auto us = static_cast<std::size_t>(s);
  const unsigned count = static_cast<unsigned>(s * s);
  for (int y = 0; y < camera.height_px; ++y) {
    for (int x = 0; x < camera.width_px; ++x) {
      unsigned sum[3] = {0, 0, 0};
      for (std::size_t dy = 0; dy < us; ++dy) {
        const std::uint8_t* p =
            &samples[(static_cast<std::size_t>(y) * us + dy) * big_row + static_cast<std::size_t>(x) * us * 3];
        for (std::size_t dx = 0; dx < us; ++dx, p += 3) {
          sum[0] += p[0];
          sum[1] += p[1];
          sum[2] += p[2];
        }
      }
      std::uint8_t* out = image->At(x, y);
      for (int c = 0; c < 3; ++c) out[c] = static_cast<std::uint8_t>((sum[c] + count / 2) / count);
    }
  }
}

void Renderer::RenderClasses(const Eigen::Isometry3d& X_FC, const CameraSpec& camera, ClassImage* image) {
  Impl::CheckCamera(camera);
  impl_->Begin(camera, Eigen::Vector3d::Zero());
  impl_->Draw(X_FC, camera, Impl::Pass::kClasses);
  image->Resize(camera.width_px, camera.height_px);
  Impl::ReadBack(camera.width_px, camera.height_px, GL_RED, 1, image->pixels.data());
}

void Renderer::RenderClearOnly(const CameraSpec& camera, RgbImage* image) {
  Impl::CheckCamera(camera);
  impl_->Begin(camera, impl_->options.background_rgb);
  image->Resize(camera.width_px, camera.height_px);
  Impl::ReadBack(camera.width_px, camera.height_px, GL_RGB, 3, image->pixels.data());
}

long Renderer::UploadedTriangles() const { return impl_->triangles; }

CameraSpec OverviewCamera(int width_px, int height_px, double horizontal_fov) {
  CameraSpec spec;
  spec.width_px = width_px;
  spec.height_px = height_px;
  spec.horizontal_fov = horizontal_fov;
  spec.vertical_fov = 2 * std::atan(std::tan(horizontal_fov / 2) * height_px / width_px);
  spec.frame_rate = 30;
  return spec;
}

Eigen::Isometry3d LookAt(const Eigen::Vector3d& p_FEye, const Eigen::Vector3d& p_FTarget,
                         const Eigen::Vector3d& up_F) {
  const Eigen::Vector3d z = (p_FTarget - p_FEye).normalized();
  Eigen::Vector3d x = z.cross(up_F);
  if (x.norm() < 1e-9) x = z.unitOrthogonal();  // looking along up: any right
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Isometry3d X_FC = Eigen::Isometry3d::Identity();
  X_FC.linear().col(0) = x;
  X_FC.linear().col(1) = y;
  X_FC.linear().col(2) = z;
  X_FC.translation() = p_FEye;
  return X_FC;
}

}  // namespace uchile::sim
