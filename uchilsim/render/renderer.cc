#include "uchilsim/render/renderer.h"

// OpenGL 1.5 buffer objects (glGenBuffers, ...) are declared by glext.h only
// with prototypes requested; libOSMesa exports them.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <array>
#include <assimp/Importer.hpp>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <utility>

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

  // Closed: every edge is shared by exactly two triangles that run it in
  // opposite directions (a consistently wound, watertight surface).
  // Primitives are closed by construction.
  bool closed = true;
};

// Whether a mesh is closed and wound counter-clockwise seen from outside
// (positive signed volume): then its back faces can be culled and one-sided
// lighting suffices. Vertices are matched by position to 1e-7 m.
bool ClosedAndOutward(const TriangleSoup& soup) {
  std::map<std::array<long long, 3>, int> ids;
  auto id = [&](std::size_t vertex) {
    std::array<long long, 3> key{};
    for (std::size_t k = 0; k < 3; ++k) key[k] = std::llround(soup.positions[3 * vertex + k] * 1e7);
    return ids.emplace(key, static_cast<int>(ids.size())).first->second;
  };
  std::map<std::pair<int, int>, int> edges;  // directed edge -> count
  double volume6 = 0;
  for (std::size_t t = 0; t < soup.size(); ++t) {
    const int a = id(3 * t), b = id(3 * t + 1), c = id(3 * t + 2);
    if (a == b || b == c || c == a) continue;  // degenerate
    for (auto [from, to] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}}) ++edges[{from, to}];
    const Eigen::Map<const Eigen::Vector3f> p0(&soup.positions[9 * t]),
        p1(&soup.positions[9 * t + 3]), p2(&soup.positions[9 * t + 6]);
    volume6 += static_cast<double>(p0.dot(p1.cross(p2)));
  }
  for (const auto& [edge, count] : edges) {
    if (count != 1) return false;
    const auto reverse = edges.find({edge.second, edge.first});
    if (reverse == edges.end() || reverse->second != 1) return false;
  }
  return volume6 > 0;
}

// Each face is a grid of cells no longer than `cell` along either side, so that
// wireframe and point modes show large surfaces (the carpet) as surfaces; the
// grids of two faces agree along their shared edge (no T-junctions).
TriangleSoup TessellateBox(const Eigen::Vector3d& size, double cell) {
  TriangleSoup soup;
  const Eigen::Vector3d h = size / 2;
  std::array<int, 3> cells{};
  for (int i = 0; i < 3; ++i)
    cells[static_cast<std::size_t>(i)] =
        std::max(1, static_cast<int>(std::ceil(size[i] / cell - 1e-9)));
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
          const Eigen::Vector3d a = corner(iu, iv), b = corner(iu + 1, iv),
                                c = corner(iu + 1, iv + 1), d = corner(iu, iv + 1);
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
    return Eigen::Vector3d(std::cos(theta) * std::cos(phi), std::cos(theta) * std::sin(phi),
                           std::sin(theta));
  };
  for (int j = 0; j < stacks; ++j) {
    for (int i = 0; i < slices; ++i) {
      const Eigen::Vector3d a = point(i, j), b = point(i + 1, j), c = point(i + 1, j + 1),
                            d = point(i, j + 1);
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
    const double a0 = 2 * std::numbers::pi * i / slices,
                 a1 = 2 * std::numbers::pi * (i + 1) / slices;
    const Eigen::Vector3d n0(std::cos(a0), std::sin(a0), 0), n1(std::cos(a1), std::sin(a1), 0);
    const Eigen::Vector3d b0 = r * n0 - Eigen::Vector3d(0, 0, h),
                          b1 = r * n1 - Eigen::Vector3d(0, 0, h);
    const Eigen::Vector3d t0 = r * n0 + Eigen::Vector3d(0, 0, h),
                          t1 = r * n1 + Eigen::Vector3d(0, 0, h);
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
  const aiScene* scene = importer.ReadFile(
      file, aiProcess_Triangulate | aiProcess_GenSmoothNormals | aiProcess_JoinIdenticalVertices |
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
  soup.closed = ClosedAndOutward(soup);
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

// A box in G with the mesh's projected areas along the three axes of G,
// centred on its bounding box: at a few pixels it covers about as many pixels
// as the mesh from any side, where the bounding box would cover more (a
// tapered leg fills about half of its). Flat meshes get their bounding box.
TriangleSoup EquivalentBox(const TriangleSoup& soup) {
  Eigen::Vector3d projected = Eigen::Vector3d::Zero();  // area seen along x, y, z
  for (std::size_t t = 0; t < soup.size(); ++t) {
    const Eigen::Map<const Eigen::Vector3f> p0(&soup.positions[9 * t]),
        p1(&soup.positions[9 * t + 3]), p2(&soup.positions[9 * t + 6]);
    projected += 0.5 * (p1 - p0).cross(p2 - p0).cast<double>().cwiseAbs();
  }
  if (soup.closed) projected /= 2;  // a closed surface covers each point twice
  Eigen::Vector3d size = soup.max - soup.min;
  if (projected.minCoeff() > 1e-12) {
    const double x = projected.x(), y = projected.y(), z = projected.z();
    size = Eigen::Vector3d(std::sqrt(y * z / x), std::sqrt(x * z / y), std::sqrt(x * y / z));
  }
  TriangleSoup box = TessellateBox(size, std::numeric_limits<double>::infinity());
  const Eigen::Vector3f centre = ((soup.min + soup.max) / 2).cast<float>();
  for (std::size_t i = 0; i < box.positions.size(); ++i) box.positions[i] += centre[i % 3];
  box.min += centre.cast<double>();
  box.max += centre.cast<double>();
  return box;
}

}  // namespace

RenderMode RenderModeFromName(const std::string& name) {
  if (name == "solid") return RenderMode::kSolid;
  if (name == "wireframe") return RenderMode::kWireframe;
  if (name == "bounding_boxes") return RenderMode::kBoundingBoxes;
  if (name == "points") return RenderMode::kPoints;
  throw std::invalid_argument("render mode '" + name +
                              "': expected solid, wireframe, bounding_boxes or points");
}

struct Renderer::Impl {
  // One geometry, tessellated or loaded once and shared by every visual that
  // uses it: unique vertices (position, normal) and triangles as indices.
  struct IndexedTriangles {
    std::vector<Eigen::Vector3f> positions, normals;
    std::vector<std::uint32_t> indices;
  };
  struct GeometryData {
    IndexedTriangles full;
    // Meshes: their EquivalentBox, drawn when the link is small in the image.
    std::optional<IndexedTriangles> coarse;
    Eigen::Vector3d min, max;  // bounding box in G
    bool closed = true;
    GLuint box_edges = 0;  // display list: the 12 edges of the bounding box
  };
  // A vertex of a link's merged buffer, in L: 32 bytes.
  struct Vertex {
    GLfloat position[3];
    GLfloat normal[3];
    GLubyte rgba[4];        // lit colour (tint applied), 0..255
    GLubyte class_rgba[4];  // ColorClass in red, for class images
  };
  // One link of one body: all its visuals merged into one vertex and one
  // index buffer (X_LG and colours baked in), closed surfaces (primitives and
  // closed meshes: back faces culled in solid passes) before open meshes (not
  // culled, lit from both sides): one draw call per link (or group) and kind. Also a
  // display list of its visuals' bounding boxes and a sphere bounding it all
  // in L for frustum culling.
  struct LinkBuffers {
    GLuint vertices = 0, indices = 0;
    GLsizei closed_indices = 0, open_indices = 0;
  };
  // Three versions: `solid` (boxes in solid_box_cell cells: the lit and class
  // passes), `gridded` (boxes in box_cell cells: wireframe and points) and
  // `coarse` (meshes as equivalent boxes; only if the link has a mesh).
  // Visuals of a link that lie apart (the field's beacons and goals) are
  // drawn in groups, each with its own bounding sphere, so that frustum
  // culling skips those out of view.
  struct DrawGroup {
    LinkBuffers solid, gridded, coarse;
    Eigen::Vector3d p_LCentre = Eigen::Vector3d::Zero();
    double radius = 0;
  };
  struct LinkDraw {
    std::vector<DrawGroup> groups;
    bool has_coarse = false;
    GLuint boxes = 0;
    Eigen::Vector3d p_LCentre = Eigen::Vector3d::Zero();
    double radius = -1;  // < 0: nothing to draw
  };
  struct Body {
    std::string name;
    std::vector<LinkDraw> links;
    std::vector<Eigen::Isometry3d> X_FL;
    bool visible = true;
  };
  enum class Pass { kLit, kClasses, kWireframe, kPoints, kBoxes };

  RendererOptions options;
  OSMesaContext context = nullptr;
  std::vector<std::uint8_t> buffer;  // the OSMesa colour buffer, RGBA, bottom row first
  int buffer_width = 0, buffer_height = 0;
  std::map<std::string, GeometryData> geometries;
  std::vector<Body> bodies;
  std::vector<GLuint> lists;          // every display list made, for the destructor
  std::vector<GLuint> buffers;        // every buffer object made
  std::vector<std::uint8_t> samples;  // supersampled RGB before the box filter
  long triangles = 0;
  int links_drawn = 0, links_culled = 0, links_coarse = 0;  // in the last frame

  explicit Impl(const RendererOptions& o) : options(o) {
    if (options.width_px <= 0 || options.height_px <= 0) {
      throw std::runtime_error("Renderer: framebuffer size must be positive");
    }
    if (options.supersampling < 1 || options.supersampling > 4) {
      throw std::runtime_error("Renderer: supersampling must be 1 to 4, got " +
                               std::to_string(options.supersampling));
    }
    if (!(options.box_cell > 0) || !(options.solid_box_cell > 0)) {
      throw std::runtime_error("Renderer: box_cell and solid_box_cell must be positive");
    }
    context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    if (context == nullptr) throw std::runtime_error("Renderer: OSMesaCreateContextExt failed");
    Bind(options.width_px, options.height_px);
    SetUpState();
  }

  ~Impl() {
    if (context == nullptr) return;
    MakeCurrent();
    for (GLuint list : lists) glDeleteLists(list, 1);
    if (!buffers.empty()) glDeleteBuffers(static_cast<GLsizei>(buffers.size()), buffers.data());
    // Unbind before destroying: Mesa keeps a pointer to the current context,
    // and the next OSMesaMakeCurrent (another Renderer) would use it.
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(context);
  }

  // Makes the context current on a buffer of at least w x h.
  void Bind(int w, int h) {
    if (w > buffer_width || h > buffer_height) {
      buffer_width = std::max(w, buffer_width);
      buffer_height = std::max(h, buffer_height);
      buffer.assign(
          static_cast<std::size_t>(buffer_width) * static_cast<std::size_t>(buffer_height) * 4, 0);
      if (!OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, buffer_width,
                             buffer_height)) {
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
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    const GLfloat a = static_cast<GLfloat>(options.ambient),
                  d = static_cast<GLfloat>(options.diffuse);
    const GLfloat ambient[4] = {a, a, a, 1}, diffuse[4] = {d, d, d, 1}, none[4] = {0, 0, 0, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);  // on only while open meshes are drawn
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

  GLuint NewBuffer(GLenum target, std::size_t bytes, const void* data) {
    GLuint id = 0;
    glGenBuffers(1, &id);
    if (id == 0) throw std::runtime_error("Renderer: glGenBuffers failed");
    buffers.push_back(id);
    glBindBuffer(target, id);
    glBufferData(target, static_cast<GLsizeiptr>(bytes), data, GL_STATIC_DRAW);
    glBindBuffer(target, 0);
    return id;
  }

  // Identical vertices (position and normal) are shared, so that each is
  // transformed and lit once per draw.
  static IndexedTriangles Indexed(const TriangleSoup& soup) {
    IndexedTriangles out;
    std::map<std::array<float, 6>, std::uint32_t> index_of;
    for (std::size_t i = 0; i < soup.positions.size(); i += 3) {
      const std::array<float, 6> vertex{soup.positions[i],     soup.positions[i + 1],
                                        soup.positions[i + 2], soup.normals[i],
                                        soup.normals[i + 1],   soup.normals[i + 2]};
      const auto [it, added] =
          index_of.emplace(vertex, static_cast<std::uint32_t>(out.positions.size()));
      if (added) {
        out.positions.emplace_back(vertex[0], vertex[1], vertex[2]);
        out.normals.emplace_back(vertex[3], vertex[4], vertex[5]);
      }
      out.indices.push_back(it->second);
    }
    return out;
  }

  // Boxes come in two tessellations: `gridded` (box_cell) for the wireframe
  // and point modes, else solid_box_cell: filled and flat lit they look the
  // same, and the 0.25 m carpet grid cost about half of a field frame.
  const GeometryData& GeometryFor(const Geometry& g, bool gridded) {
    const bool grid_box = gridded && g.type == Geometry::Type::kBox;
    const std::string key = GeometryKey(g) + (grid_box ? " gridded" : "");
    if (auto it = geometries.find(key); it != geometries.end()) return it->second;
    TriangleSoup soup;
    switch (g.type) {
      case Geometry::Type::kBox:
        soup = TessellateBox(g.box_size, grid_box ? options.box_cell : options.solid_box_cell);
        break;
      case Geometry::Type::kSphere:
        soup = TessellateSphere(g.radius, options.sphere_slices, options.sphere_stacks);
        break;
      case Geometry::Type::kCylinder:
        soup = TessellateCylinder(g.radius, g.length, options.cylinder_slices);
        break;
      case Geometry::Type::kMesh:
        soup = LoadMesh(g.mesh_file, g.mesh_scale);
        break;
    }
    GeometryData out;
    out.closed = soup.closed;
    out.min = soup.min;
    out.max = soup.max;
    triangles += static_cast<long>(soup.size());
    out.full = Indexed(soup);
    if (g.type == Geometry::Type::kMesh) out.coarse = Indexed(EquivalentBox(soup));
    out.box_edges = NewList();
    glNewList(out.box_edges, GL_COMPILE);
    glBegin(GL_LINES);
    const Eigen::Vector3d& lo = soup.min;
    const Eigen::Vector3d& hi = soup.max;
    auto corner = [&](int bits) {
      return Eigen::Vector3d((bits & 1) ? hi.x() : lo.x(), (bits & 2) ? hi.y() : lo.y(),
                             (bits & 4) ? hi.z() : lo.z());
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
    return geometries.emplace(key, std::move(out)).first->second;
  }

  enum class Version { kSolid, kGridded, kCoarse };

  // Merges `visuals` of one link (tint applied) into one vertex and one index
  // buffer of the given version.
  LinkBuffers Upload(const std::vector<Visual>& visuals, Version version) {
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> closed_indices, open_indices;
    for (const Visual& v : visuals) {
      const GeometryData& g = GeometryFor(v.geometry, version == Version::kGridded);
      const bool coarse = version == Version::kCoarse && g.coarse;
      const IndexedTriangles& t = coarse ? *g.coarse : g.full;
      const auto base = static_cast<std::uint32_t>(vertices.size());
      const Eigen::Isometry3f X_LG = v.X_LG.cast<float>();
      for (std::size_t i = 0; i < t.positions.size(); ++i) {
        Vertex vertex{};
        const Eigen::Vector3f p_L = X_LG * t.positions[i];
        const Eigen::Vector3f n_L = X_LG.linear() * t.normals[i];
        for (int k = 0; k < 3; ++k) {
          vertex.position[k] = p_L[k];
          vertex.normal[k] = n_L[k];
        }
        for (int k = 0; k < 4; ++k) {
          vertex.rgba[k] = static_cast<GLubyte>(std::lround(std::clamp(v.rgba[k], 0.0, 1.0) * 255));
        }
        vertex.class_rgba[0] = static_cast<GLubyte>(v.color_class);
        vertex.class_rgba[3] = 255;
        vertices.push_back(vertex);
      }
      // An equivalent box is closed even where its mesh is not.
      std::vector<std::uint32_t>& indices = g.closed || coarse ? closed_indices : open_indices;
      for (std::uint32_t index : t.indices) indices.push_back(base + index);
    }
    LinkBuffers uploaded;
    uploaded.closed_indices = static_cast<GLsizei>(closed_indices.size());
    uploaded.open_indices = static_cast<GLsizei>(open_indices.size());
    closed_indices.insert(closed_indices.end(), open_indices.begin(), open_indices.end());
    uploaded.vertices =
        NewBuffer(GL_ARRAY_BUFFER, vertices.size() * sizeof(Vertex), vertices.data());
    uploaded.indices =
        NewBuffer(GL_ELEMENT_ARRAY_BUFFER, closed_indices.size() * sizeof(std::uint32_t),
                  closed_indices.data());
    return uploaded;
  }

  // The centre and radius of a sphere around `points`.
  static std::pair<Eigen::Vector3d, double> BoundingSphere(
      const std::vector<Eigen::Vector3d>& points) {
    Eigen::Vector3d lo = points[0], hi = points[0];
    for (const Eigen::Vector3d& p : points) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    const Eigen::Vector3d centre = (lo + hi) / 2;
    double radius = 0;
    for (const Eigen::Vector3d& p : points) radius = std::max(radius, (p - centre).norm());
    return {centre, radius};
  }

  // [m] Visuals within a sphere of this radius share a draw group; larger
  // ones (the carpet, long lines) share one. Each group costs a draw call
  // (~1.3 us on llvmpipe), a beacon out of view saves ~400 triangles.
  static constexpr double kGroupRadius = 0.3;

  LinkDraw MakeLink(const std::vector<Visual>& visuals) {
    LinkDraw link;
    if (visuals.empty()) return link;
    bool has_box = false;
    for (const Visual& v : visuals) {
      GeometryFor(v.geometry, false);  // makes display lists: not inside another
      GeometryFor(v.geometry, true);
      has_box |= v.geometry.type == Geometry::Type::kBox;
      link.has_coarse |= v.geometry.type == Geometry::Type::kMesh;
    }
    std::vector<Eigen::Vector3d> corners_L;
    link.boxes = NewList();
    glNewList(link.boxes, GL_COMPILE);
    for (const Visual& v : visuals) {
      const GeometryData& g = GeometryFor(v.geometry, false);
      for (int bits = 0; bits < 8; ++bits) {
        const Eigen::Vector3d p_G((bits & 1) ? g.max.x() : g.min.x(),
                                  (bits & 2) ? g.max.y() : g.min.y(),
                                  (bits & 4) ? g.max.z() : g.min.z());
        corners_L.push_back(v.X_LG * p_G);
      }
      glColor4d(v.rgba[0], v.rgba[1], v.rgba[2], v.rgba[3]);
      const Eigen::Matrix4d X = v.X_LG.matrix();
      glPushMatrix();
      glMultMatrixd(X.data());
      glCallList(g.box_edges);
      glPopMatrix();
    }
    glEndList();
    std::tie(link.p_LCentre, link.radius) = BoundingSphere(corners_L);

    // Groups, greedily in Description order: group 0 for the large visuals.
    std::vector<std::vector<Visual>> members(1);
    std::vector<std::vector<Eigen::Vector3d>> member_corners(1);
    for (std::size_t i = 0; i < visuals.size(); ++i) {
      const std::vector<Eigen::Vector3d> corners(
          corners_L.begin() + static_cast<std::ptrdiff_t>(8 * i),
          corners_L.begin() + static_cast<std::ptrdiff_t>(8 * i + 8));
      std::size_t group = 0;
      if (BoundingSphere(corners).second <= kGroupRadius) {
        for (group = 1; group < members.size(); ++group) {
          std::vector<Eigen::Vector3d> merged = member_corners[group];
          merged.insert(merged.end(), corners.begin(), corners.end());
          if (BoundingSphere(merged).second <= kGroupRadius) break;
        }
        if (group == members.size()) {
          members.emplace_back();
          member_corners.emplace_back();
        }
      }
      members[group].push_back(visuals[i]);
      member_corners[group].insert(member_corners[group].end(), corners.begin(), corners.end());
    }
    for (std::size_t group = 0; group < members.size(); ++group) {
      if (members[group].empty()) continue;
      DrawGroup drawn;
      drawn.solid = Upload(members[group], Version::kSolid);
      drawn.gridded = has_box ? Upload(members[group], Version::kGridded) : drawn.solid;
      if (link.has_coarse) drawn.coarse = Upload(members[group], Version::kCoarse);
      std::tie(drawn.p_LCentre, drawn.radius) = BoundingSphere(member_corners[group]);
      link.groups.push_back(drawn);
    }
    return link;
  }

  BodyId AddBody(const Description& description, const std::string& instance_name,
                 const std::optional<Eigen::Vector4d>& tint) {
    for (const Body& body : bodies) {
      if (body.name == instance_name) {
        throw std::invalid_argument("Renderer::AddBody: a body named '" + instance_name +
                                    "' exists already");
      }
    }
    MakeCurrent();
    Body body;
    body.name = instance_name;
    body.X_FL.assign(description.links.size(), Eigen::Isometry3d::Identity());
    for (const Link& link : description.links) {
      std::vector<Visual> painted = link.visuals;  // as this body draws them: the tint applied
      for (Visual& v : painted) {
        if (tint && v.material == "robot_body") {
          v.rgba = v.rgba.cwiseProduct(*tint);
          v.color_class = (*tint)[0] >= (*tint)[2] ? ColorClass::kRed : ColorClass::kBlue;
        }
      }
      body.links.push_back(MakeLink(painted));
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
      throw std::invalid_argument(
          "Renderer: the camera spec needs a positive size and fields of view in (0, pi)");
    }
  }

  // Binds, sets the viewport and clears to `clear`.
  void Begin(const CameraSpec& camera, const Eigen::Vector3d& clear) {
    Bind(camera.width_px, camera.height_px);
    glViewport(0, 0, camera.width_px, camera.height_px);
    glScissor(0, 0, camera.width_px, camera.height_px);
    glClearColor(static_cast<GLfloat>(clear[0]), static_cast<GLfloat>(clear[1]),
                 static_cast<GLfloat>(clear[2]), 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }

  // `supersampling`: rendered pixels per image pixel, for the coarse threshold.
  void Draw(const Eigen::Isometry3d& X_FC, const CameraSpec& camera, Pass pass,
            int supersampling = 1) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    const double near = options.near_clip;
    const double tx = near * std::tan(camera.horizontal_fov / 2),
                 ty = near * std::tan(camera.vertical_fov / 2);
    glFrustum(-tx, tx, -ty, ty, near, options.far_clip);
    // OpenGL eye frame E: +x right, +y up, -z forward; C: +x right, +y down, +z forward.
    glMatrixMode(GL_MODELVIEW);
    Eigen::Isometry3d X_EC = Eigen::Isometry3d::Identity();
    X_EC.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();
    const Eigen::Matrix4d X_EF = (X_EC * X_FC.inverse()).matrix();
    glLoadMatrixd(X_EF.data());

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
    glPolygonMode(GL_FRONT_AND_BACK, pass == Pass::kWireframe ? GL_LINE
                                     : pass == Pass::kPoints  ? GL_POINT
                                                              : GL_FILL);
    // State changes make Mesa revalidate: culling is set once per pass, and
    // changed only around open meshes.
    const bool cull = pass == Pass::kLit || pass == Pass::kClasses;
    if (cull) glEnable(GL_CULL_FACE);
    if (pass != Pass::kBoxes) {
      glEnableClientState(GL_VERTEX_ARRAY);
      glEnableClientState(GL_COLOR_ARRAY);
      if (lit) glEnableClientState(GL_NORMAL_ARRAY);
    }

    // Frustum culling: the inward normals of the four side planes in C (they
    // pass through the origin of C) and the near and far planes.
    const double ch = std::cos(camera.horizontal_fov / 2), sh = std::sin(camera.horizontal_fov / 2);
    const double cv = std::cos(camera.vertical_fov / 2), sv = std::sin(camera.vertical_fov / 2);
    const Eigen::Vector3d planes[4] = {{ch, 0, sh}, {-ch, 0, sh}, {0, cv, sv}, {0, -cv, sv}};
    const Eigen::Isometry3d X_CF = X_FC.inverse();
    auto outside = [&](const Eigen::Vector3d& p_C, double r) {
      if (p_C.z() < options.near_clip - r || p_C.z() > options.far_clip + r) return true;
      for (const Eigen::Vector3d& normal : planes) {
        if (normal.dot(p_C) < -r) return true;
      }
      return false;
    };

    // Coarse links: the bounding sphere's projected diameter, at most
    // 2 f r / (z - r), below the threshold (lit and class passes only).
    const bool may_coarsen =
        (pass == Pass::kLit || pass == Pass::kClasses) && options.coarse_link_px > 0;
    const double focal_px = std::max(camera.width_px / 2.0 / std::tan(camera.horizontal_fov / 2),
                                     camera.height_px / 2.0 / std::tan(camera.vertical_fov / 2));
    const double coarse_px = options.coarse_link_px * supersampling;
    auto coarse = [&](const Eigen::Vector3d& p_C, double r) {
      const double depth = p_C.z() - r;
      return depth > options.near_clip && 2 * focal_px * r < coarse_px * depth;
    };

    constexpr auto kStride = static_cast<GLsizei>(sizeof(Vertex));
    auto offset = [](std::size_t bytes) { return reinterpret_cast<const void*>(bytes); };
    links_drawn = 0;
    links_culled = 0;
    links_coarse = 0;
    for (const Body& body : bodies) {
      if (!body.visible) continue;
      for (std::size_t l = 0; l < body.links.size(); ++l) {
        const LinkDraw& link = body.links[l];
        if (link.radius < 0) continue;
        const Eigen::Vector3d p_CCentre = X_CF * (body.X_FL[l] * link.p_LCentre);
        if (outside(p_CCentre, link.radius)) {
          ++links_culled;
          continue;
        }
        ++links_drawn;
        const bool draw_coarse = may_coarsen && link.has_coarse && coarse(p_CCentre, link.radius);
        links_coarse += draw_coarse ? 1 : 0;
        const Eigen::Matrix4d X_FL = body.X_FL[l].matrix();
        glPushMatrix();
        glMultMatrixd(X_FL.data());
        if (pass == Pass::kBoxes) glCallList(link.boxes);
        for (const DrawGroup& group : link.groups) {
          if (pass == Pass::kBoxes) break;
          if (link.groups.size() > 1 &&
              outside(X_CF * (body.X_FL[l] * group.p_LCentre), group.radius)) {
            continue;
          }
          const LinkBuffers& drawn = draw_coarse ? group.coarse
                                     : pass == Pass::kWireframe || pass == Pass::kPoints
                                         ? group.gridded
                                         : group.solid;
          glBindBuffer(GL_ARRAY_BUFFER, drawn.vertices);
          glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, drawn.indices);
          glVertexPointer(3, GL_FLOAT, kStride, offset(offsetof(Vertex, position)));
          if (lit) glNormalPointer(GL_FLOAT, kStride, offset(offsetof(Vertex, normal)));
          if (pass == Pass::kClasses) {
            glColorPointer(4, GL_UNSIGNED_BYTE, kStride, offset(offsetof(Vertex, class_rgba)));
          } else {
            glColorPointer(4, GL_UNSIGNED_BYTE, kStride, offset(offsetof(Vertex, rgba)));
          }
          if (drawn.closed_indices > 0) {
            glDrawElements(GL_TRIANGLES, drawn.closed_indices, GL_UNSIGNED_INT, nullptr);
          }
          if (drawn.open_indices > 0) {  // open meshes: not culled, lit from both sides
            glDisable(GL_CULL_FACE);
            if (lit) glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
            glDrawElements(
                GL_TRIANGLES, drawn.open_indices, GL_UNSIGNED_INT,
                offset(static_cast<std::size_t>(drawn.closed_indices) * sizeof(std::uint32_t)));
            if (lit) glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
            if (cull) glEnable(GL_CULL_FACE);
          }
        }
        glPopMatrix();
      }
    }
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisable(GL_CULL_FACE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  }

  // Copies the bottom-left w x h of the framebuffer into `out` (top row
  // first), the first `channels` of each RGBA pixel. OSMesa draws into
  // `buffer`, ours, so it is read directly once drawing has finished:
  // glReadPixels converted and flipped in two passes at twice the cost.
  void ReadBack(int w, int h, std::size_t channels, std::uint8_t* out) {
    glFinish();
    const auto width = static_cast<std::size_t>(w);
    const std::size_t stride = static_cast<std::size_t>(buffer_width) * 4;
    for (int y = 0; y < h; ++y) {
      const std::uint8_t* in = buffer.data() + static_cast<std::size_t>(h - 1 - y) * stride;
      std::uint8_t* row = out + static_cast<std::size_t>(y) * width * channels;
      if (channels == 1) {
        for (std::size_t x = 0; x < width; ++x) row[x] = in[4 * x];
      } else {
        for (std::size_t x = 0; x < width; ++x) {
          row[3 * x] = in[4 * x];
          row[3 * x + 1] = in[4 * x + 1];
          row[3 * x + 2] = in[4 * x + 2];
        }
      }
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
    throw std::invalid_argument("Renderer::SetLinkPoses(" + b.name +
                                "): " + std::to_string(X_FL.size()) + " poses for " +
                                std::to_string(b.X_FL.size()) + " links");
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

void Renderer::RenderCamera(const Eigen::Isometry3d& X_FC, const CameraSpec& camera,
                            RgbImage* image, RenderMode mode) {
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
  impl_->Draw(X_FC, rendered, pass, s);
  image->Resize(camera.width_px, camera.height_px);
  if (s == 1) {
    impl_->ReadBack(camera.width_px, camera.height_px, 3, image->pixels.data());
    return;
  }
  // Box filter of s x s samples per pixel, rounded to nearest.
  std::vector<std::uint8_t>& samples = impl_->samples;
  samples.resize(static_cast<std::size_t>(rendered.width_px) *
                 static_cast<std::size_t>(rendered.height_px) * 3);
  impl_->ReadBack(rendered.width_px, rendered.height_px, 3, samples.data());
  const auto big_row = static_cast<std::size_t>(rendered.width_px) * 3;
  const auto us = static_cast<std::size_t>(s);
  const unsigned count = static_cast<unsigned>(s * s);
  for (int y = 0; y < camera.height_px; ++y) {
    for (int x = 0; x < camera.width_px; ++x) {
      unsigned sum[3] = {0, 0, 0};
      for (std::size_t dy = 0; dy < us; ++dy) {
        const std::uint8_t* p = &samples[(static_cast<std::size_t>(y) * us + dy) * big_row +
                                         static_cast<std::size_t>(x) * us * 3];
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

void Renderer::RenderClasses(const Eigen::Isometry3d& X_FC, const CameraSpec& camera,
                             ClassImage* image) {
  Impl::CheckCamera(camera);
  impl_->Begin(camera, Eigen::Vector3d::Zero());
  impl_->Draw(X_FC, camera, Impl::Pass::kClasses);
  image->Resize(camera.width_px, camera.height_px);
  impl_->ReadBack(camera.width_px, camera.height_px, 1, image->pixels.data());
}

void Renderer::RenderClearOnly(const CameraSpec& camera, RgbImage* image) {
  Impl::CheckCamera(camera);
  impl_->Begin(camera, impl_->options.background_rgb);
  image->Resize(camera.width_px, camera.height_px);
  impl_->ReadBack(camera.width_px, camera.height_px, 3, image->pixels.data());
}

Renderer::Stats Renderer::GetStats() const {
  Stats stats;
  stats.triangles = impl_->triangles;
  stats.geometries = static_cast<int>(impl_->geometries.size());
  for (const auto& [key, g] : impl_->geometries) stats.open_geometries += g.closed ? 0 : 1;
  stats.links_drawn = impl_->links_drawn;
  stats.links_culled = impl_->links_culled;
  stats.links_coarse = impl_->links_coarse;
  return stats;
}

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
