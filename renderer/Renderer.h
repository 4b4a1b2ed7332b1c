// SPDX-License-Identifier: GPL-3.0-or-later
// Renderer: draws a Scene with OpenGL 3.3 core into the framebuffer bound when draw() is
// called, in whatever context is current (a QOpenGLWidget's, or OSMesa's offscreen). It keeps
// the GPU copies of meshes between frames; one Renderer belongs to one context.
#pragma once

#include "Camera.h"
#include "GlFunctions.h"
#include "RenderStyle.h"
#include "scene/Scene.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace gaitsym::render {

class Renderer {
public:
    Renderer() = default;
    ~Renderer() = default; // call release() first, with the context current
    Renderer(const Renderer &) = delete;
    Renderer &operator=(const Renderer &) = delete;

    // Resolves the GL functions and builds the shaders and shapes. The context must be
    // current. Returns false with a message when it cannot.
    bool initialise(ProcResolver resolve, void *context, std::string &error);
    // Frees the GL objects (the context must be current).
    void release();
    bool initialised() const { return m_program != 0; }
    const GlFunctions &gl() const { return m_gl; }
    // GL_VERSION and GL_RENDERER, for About boxes and logs.
    std::string description() const;

    // Draws the scene seen by the camera (tracking already applied) into the bound framebuffer
    // of width × height pixels.
    void draw(const scene::Scene &scene, const Camera &camera, const RenderStyle &style, int width,
              int height);

    // Meshes kept on the GPU (for tests of the per-file cache).
    size_t meshCount() const { return m_meshes.size(); }

private:
    struct GpuMesh {
        GLuint vao = 0, vbo = 0, ebo = 0;
        GLsizei indexCount = 0;
        double creaseDegrees = 0; // the crease angle its normals were made with
    };
    struct Item {
        const GpuMesh *mesh = nullptr;
        Eigen::Matrix4f model;
        Colour colour;
        int mode = 0;
        bool twoSided = false;
        bool wireframe = false;
        bool castsShadow = true;          // when opaque and lit
        const GpuMesh *outline = nullptr; // a coarser copy for its shadow; null: the mesh
    };
    GpuMesh upload(const std::vector<Eigen::Vector3f> &vertices,
                   const std::vector<std::array<std::uint32_t, 3>> &triangles,
                   double creaseDegrees);
    void free(GpuMesh &mesh);
    // A body mesh on the GPU, and its outline for shadows.
    struct MeshEntry {
        std::shared_ptr<const scene::Mesh> mesh;
        GpuMesh gpu, outline;
    };
    const MeshEntry &meshFor(const std::shared_ptr<const scene::Mesh> &mesh, double creaseDegrees);
    void setFrameUniforms(const Camera &camera, const RenderStyle &style, int width, int height);
    void drawShadows(const scene::Scene &scene, const RenderStyle &style, bool yUp,
                     size_t opaqueItems);
    void drawSky(const Camera &camera, bool floorShown);
    void collect(const scene::Scene &scene, const Camera &camera, const RenderStyle &style);
    void addSphere(const Eigen::Vector3d &centre, double radius, Colour colour);
    void addCylinder(const Eigen::Vector3d &from, const Eigen::Vector3d &to, double radius,
                     Colour colour);
    void addCentredCylinder(const scene::Pose &pose, double radius, double length, Colour colour);
    void addAxes(const scene::Pose &pose, double size);
    void addFloor(const scene::Plane &plane, const Camera &camera, const RenderStyle &style);
    void drawItem(const Item &item, const Eigen::Matrix4f &model, int mode);

    GlFunctions m_gl;
    GLuint m_program = 0;
    GLint m_uModel = -1, m_uNormalMatrix = -1, m_uColour = -1, m_uMode = -1;
    GpuMesh m_sphere, m_cylinder, m_box, m_quad;
    std::map<const scene::Mesh *, MeshEntry> m_meshes;
    std::vector<Item> m_items;
    Eigen::Vector3d m_floorU = Eigen::Vector3d::UnitX(), m_floorV = Eigen::Vector3d::UnitY();
    Eigen::Vector3d m_floorCentre = Eigen::Vector3d::Zero(); // under the camera's target
};

} // namespace gaitsym::render
