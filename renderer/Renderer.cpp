// SPDX-License-Identifier: GPL-3.0-or-later
// Renderer: shapes, shaders and the draw list.
#include "Renderer.h"

#include "Normals.h"
#include "Shaders.h"
#include "Simplify.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace gaitsym::render {

Colour activationColour(double activation, float alpha)
{
    const double a = std::clamp(activation, 0.0, 1.0);
    const double g = a < 0.5 ? 2 * a : 2 * (1 - a);
    return {float(1 - a), float(g), float(a), alpha};
}

ElementKind elementKind(scene::MarkerKind kind)
{
    switch (kind) {
    case scene::MarkerKind::Reporter:
        return ElementKind::Reporter;
    case scene::MarkerKind::DataTarget:
    case scene::MarkerKind::DataTargetCurrent:
        return ElementKind::DataTarget;
    case scene::MarkerKind::Marker:
        break;
    }
    return ElementKind::Marker;
}

namespace {

// The selected element's colour: the selection colour, as translucent as the element at most
// (a translucent geom stays see-through, but never fainter than half).
Colour selectedColour(const RenderStyle &style, Colour own)
{
    Colour c = style.selection;
    c.a = std::max(std::min(c.a, own.a), std::min(c.a, 0.5f));
    return c;
}

} // namespace

std::vector<Light> keyAndFillLights()
{
    return {{{-0.6, -1, 1.6},
             Eigen::Vector3f::Constant(0.4f),
             Eigen::Vector3f::Constant(0.8f),
             Eigen::Vector3f::Constant(0.6f)},
            {{1, -0.6, 0.2},
             Eigen::Vector3f::Zero(),
             Eigen::Vector3f::Constant(0.45f),
             Eigen::Vector3f::Zero()}};
}

std::vector<Light> gaitsym2014Lights()
{
    return {{{0.5, -1, 1}, Eigen::Vector3f::Constant(0.2f), {0.3f, 0.6f, 0.3f}, {0.4f, 0.6f, 0.4f}},
            {{0.5, 1, 1}, Eigen::Vector3f::Constant(0.2f), {0.3f, 0.3f, 0.6f}, {0.4f, 0.4f, 0.6f}},
            {{-1, 0, 0}, Eigen::Vector3f::Constant(0.2f), {0.6f, 0.3f, 0.3f}, {0.6f, 0.4f, 0.4f}},
            {{0, 0, -1},
             Eigen::Vector3f::Constant(0.1f),
             Eigen::Vector3f::Constant(0.2f),
             Eigen::Vector3f::Constant(0.3f)}};
}

RenderStyle RenderStyle::gaitsym2014()
{
    RenderStyle s;
    s.body = Colour::rgb(0, 255, 0);
    s.strapCylinder = Colour::rgb(255, 0, 255);
    s.gridFadeStart = s.gridFadeEnd = 0;
    s.shading = Shading::Flat;
    s.lights = gaitsym2014Lights();
    s.material = Material();
    s.shadows = false;
    s.sky = false;
    return s;
}

namespace {

struct Shape {
    std::vector<Eigen::Vector3f> vertices;
    std::vector<std::array<std::uint32_t, 3>> triangles;
    void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c)
    {
        triangles.push_back({a, b, c});
    }
};

// Unit sphere about the origin; triangles anticlockwise seen from outside.
Shape sphereShape(int stacks, int slices)
{
    Shape s;
    for (int i = 0; i <= stacks; ++i) {
        const double theta = std::numbers::pi * i / stacks;
        for (int j = 0; j <= slices; ++j) {
            const double phi = 2 * std::numbers::pi * j / slices;
            s.vertices.emplace_back(float(std::sin(theta) * std::cos(phi)),
                                    float(std::sin(theta) * std::sin(phi)), float(std::cos(theta)));
        }
    }
    auto at = [&](int i, int j) { return std::uint32_t(i * (slices + 1) + j); };
    for (int i = 0; i < stacks; ++i)
        for (int j = 0; j < slices; ++j) {
            if (i > 0)
                s.triangle(at(i, j), at(i + 1, j), at(i + 1, j + 1));
            if (i < stacks - 1)
                s.triangle(at(i, j), at(i + 1, j + 1), at(i, j + 1));
        }
    return s;
}

// Unit-radius cylinder along Z from z = 0 to z = 1, with caps.
Shape cylinderShape(int slices)
{
    Shape s;
    for (int j = 0; j < slices; ++j) {
        const double phi = 2 * std::numbers::pi * j / slices;
        const float x = float(std::cos(phi)), y = float(std::sin(phi));
        s.vertices.emplace_back(x, y, 0.0f);
        s.vertices.emplace_back(x, y, 1.0f);
    }
    const auto bottomCentre = std::uint32_t(s.vertices.size());
    s.vertices.emplace_back(0.0f, 0.0f, 0.0f);
    s.vertices.emplace_back(0.0f, 0.0f, 1.0f);
    const std::uint32_t topCentre = bottomCentre + 1;
    for (int j = 0; j < slices; ++j) {
        const auto b0 = std::uint32_t(2 * j), t0 = b0 + 1;
        const auto b1 = std::uint32_t(2 * ((j + 1) % slices)), t1 = b1 + 1;
        s.triangle(b0, b1, t1);
        s.triangle(b0, t1, t0);
        s.triangle(topCentre, t0, t1);
        s.triangle(bottomCentre, b1, b0);
    }
    return s;
}

// Unit cube centred on the origin.
Shape boxShape()
{
    Shape s;
    const Eigen::Vector3f X = Eigen::Vector3f::UnitX(), Y = Eigen::Vector3f::UnitY(),
                          Z = Eigen::Vector3f::UnitZ();
    const std::array<std::array<Eigen::Vector3f, 2>, 6> faces = {
        {{Y, Z}, {Z, Y}, {Z, X}, {X, Z}, {X, Y}, {Y, X}}};
    for (const auto &[u, v] : faces) {
        const Eigen::Vector3f c = 0.5f * u.cross(v);
        const auto first = std::uint32_t(s.vertices.size());
        s.vertices.push_back(c + 0.5f * (-u - v));
        s.vertices.push_back(c + 0.5f * (u - v));
        s.vertices.push_back(c + 0.5f * (u + v));
        s.vertices.push_back(c + 0.5f * (-u + v));
        s.triangle(first, first + 1, first + 2);
        s.triangle(first, first + 2, first + 3);
    }
    return s;
}

Shape quadShape()
{
    Shape s;
    s.vertices = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    s.triangles = {{0, 1, 2}, {0, 2, 3}};
    return s;
}

Eigen::Matrix4f poseMatrix(const scene::Pose &pose)
{
    Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
    m.block<3, 3>(0, 0) = pose.orientation.normalized().toRotationMatrix().cast<float>();
    m.block<3, 1>(0, 3) = pose.position.cast<float>();
    return m;
}

// The matrix that turns normals with the model matrix: the cofactor matrix of its linear part,
// det(M)·M⁻ᵀ, which is defined even for a degenerate scale (the shader normalises).
Eigen::Matrix3f normalMatrix(const Eigen::Matrix4f &model)
{
    const Eigen::Matrix3f m = model.block<3, 3>(0, 0);
    Eigen::Matrix3f n;
    n.col(0) = m.col(1).cross(m.col(2));
    n.col(1) = m.col(2).cross(m.col(0));
    n.col(2) = m.col(0).cross(m.col(1));
    return n;
}

// The projection along the direction towards a light onto the plane n·x = d:
// p ↦ p − ((n·p − d) / (n·l)) l.
Eigen::Matrix4f shadowMatrix(const Eigen::Vector3d &n, double d, const Eigen::Vector3d &l)
{
    const double k = n.dot(l);
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.block<3, 3>(0, 0) -= l * n.transpose() / k;
    m.block<3, 1>(0, 3) = l * d / k;
    return m.cast<float>();
}

// A light's direction in the world: given Z-up, turned with the axes when Y is up.
Eigen::Vector3d lightDirection(const Light &light, bool yUp)
{
    const Eigen::Vector3d d = light.direction.normalized();
    return yUp ? Eigen::Vector3d(d.x(), d.z(), -d.y()) : d;
}

Eigen::Matrix4f scaleMatrix(const Eigen::Vector3d &s)
{
    Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
    m(0, 0) = float(s.x());
    m(1, 1) = float(s.y());
    m(2, 2) = float(s.z());
    return m;
}

// Any two unit vectors completing n to a right-handed frame (u × v = n).
void planeAxes(const Eigen::Vector3d &n, Eigen::Vector3d &u, Eigen::Vector3d &v)
{
    const Eigen::Vector3d helper =
        std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    v = n.cross(helper).normalized();
    u = v.cross(n);
}

bool compileShader(const GlFunctions &gl, GLenum type, const char *source, GLuint &shader,
                   std::string &error)
{
    shader = gl.CreateShader(type);
    gl.ShaderSource(shader, 1, &source, nullptr);
    gl.CompileShader(shader);
    GLint ok = 0;
    gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok)
        return true;
    char log[2048] = {};
    gl.GetShaderInfoLog(shader, sizeof log, nullptr, log);
    error = std::string(type == GL_VERTEX_SHADER ? "vertex" : "fragment") +
            " shader does not compile: " + log;
    return false;
}

} // namespace

bool Renderer::initialise(ProcResolver resolve, void *context, std::string &error)
{
    if (!m_gl.load(resolve, context, error))
        return false;
    GLuint vs = 0, fs = 0;
    if (!compileShader(m_gl, GL_VERTEX_SHADER, shaders::sceneVert, vs, error) ||
        !compileShader(m_gl, GL_FRAGMENT_SHADER, shaders::sceneFrag, fs, error))
        return false;
    m_program = m_gl.CreateProgram();
    m_gl.AttachShader(m_program, vs);
    m_gl.AttachShader(m_program, fs);
    m_gl.LinkProgram(m_program);
    m_gl.DeleteShader(vs);
    m_gl.DeleteShader(fs);
    GLint ok = 0;
    m_gl.GetProgramiv(m_program, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[2048] = {};
        m_gl.GetProgramInfoLog(m_program, sizeof log, nullptr, log);
        error = std::string("the shaders do not link: ") + log;
        m_gl.DeleteProgram(m_program);
        m_program = 0;
        return false;
    }
    auto uniform = [&](const char *name) { return m_gl.GetUniformLocation(m_program, name); };
    m_uModel = uniform("uModel");
    m_uNormalMatrix = uniform("uNormalMatrix");
    m_uColour = uniform("uColour");
    m_uMode = uniform("uMode");

    // The shapes' normals: smooth round a sphere and a cylinder's side, hard at the rims.
    const Shape sphere = sphereShape(12, 24), cylinder = cylinderShape(24), box = boxShape(),
                quad = quadShape();
    m_sphere = upload(sphere.vertices, sphere.triangles, 45);
    m_cylinder = upload(cylinder.vertices, cylinder.triangles, 45);
    m_box = upload(box.vertices, box.triangles, 45);
    m_quad = upload(quad.vertices, quad.triangles, 45);
    return true;
}

void Renderer::release()
{
    if (!m_program)
        return;
    free(m_sphere);
    free(m_cylinder);
    free(m_box);
    free(m_quad);
    for (auto &[key, entry] : m_meshes) {
        free(entry.gpu);
        free(entry.outline);
    }
    m_meshes.clear();
    m_gl.DeleteProgram(m_program);
    m_program = 0;
}

std::string Renderer::description() const
{
    if (!m_program)
        return "not initialised";
    auto text = [&](GLenum name) {
        const auto *s = reinterpret_cast<const char *>(m_gl.GetString(name));
        return std::string(s ? s : "?");
    };
    return "OpenGL " + text(GL_VERSION) + " on " + text(GL_RENDERER);
}

void Renderer::free(GpuMesh &m)
{
    m_gl.DeleteBuffers(1, &m.vbo);
    m_gl.DeleteBuffers(1, &m.ebo);
    m_gl.DeleteVertexArrays(1, &m.vao);
    m = GpuMesh();
}

Renderer::GpuMesh Renderer::upload(const std::vector<Eigen::Vector3f> &vertices,
                                   const std::vector<std::array<std::uint32_t, 3>> &triangles,
                                   double creaseDegrees)
{
    const ShadedMesh shaded = withSmoothNormals(vertices, triangles, creaseDegrees);
    GpuMesh m;
    m.creaseDegrees = creaseDegrees;
    // One buffer: the positions, then the normals.
    const auto bytes = GLsizeiptr(shaded.positions.size() * sizeof(Eigen::Vector3f));
    m_gl.GenVertexArrays(1, &m.vao);
    m_gl.BindVertexArray(m.vao);
    m_gl.GenBuffers(1, &m.vbo);
    m_gl.BindBuffer(GL_ARRAY_BUFFER, m.vbo);
    m_gl.BufferData(GL_ARRAY_BUFFER, 2 * bytes, nullptr, GL_STATIC_DRAW);
    m_gl.BufferSubData(GL_ARRAY_BUFFER, 0, bytes, shaded.positions.data());
    m_gl.BufferSubData(GL_ARRAY_BUFFER, bytes, bytes, shaded.normals.data());
    m_gl.GenBuffers(1, &m.ebo);
    m_gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.ebo);
    m_gl.BufferData(GL_ELEMENT_ARRAY_BUFFER,
                    GLsizeiptr(shaded.indices.size() * sizeof(std::uint32_t)),
                    shaded.indices.data(), GL_STATIC_DRAW);
    m_gl.EnableVertexAttribArray(0);
    m_gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Eigen::Vector3f), nullptr);
    m_gl.EnableVertexAttribArray(1);
    m_gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Eigen::Vector3f),
                             reinterpret_cast<const void *>(bytes));
    m_gl.BindVertexArray(0);
    m.indexCount = GLsizei(shaded.indices.size());
    return m;
}

const Renderer::MeshEntry &Renderer::meshFor(const std::shared_ptr<const scene::Mesh> &mesh,
                                             double creaseDegrees)
{
    auto found = m_meshes.find(mesh.get());
    if (found != m_meshes.end()) {
        if (found->second.gpu.creaseDegrees == creaseDegrees)
            return found->second;
        free(found->second.gpu);
        free(found->second.outline);
        m_meshes.erase(found);
    }
    MeshEntry entry{mesh, upload(mesh->vertices, mesh->triangles, creaseDegrees), {}};
    // A big mesh's shadow from a copy with vertices snapped to a grid of kOutlineCells across:
    // the shadow's outline moves by less than a cell, for a small share of the triangles.
    constexpr size_t kOutlineTriangles = 2000;
    constexpr int kOutlineCells = 40;
    if (mesh->triangles.size() > kOutlineTriangles) {
        const SimpleMesh outline = clusterVertices(mesh->vertices, mesh->triangles, kOutlineCells);
        entry.outline = upload(outline.vertices, outline.triangles, creaseDegrees);
    }
    return m_meshes.emplace(mesh.get(), std::move(entry)).first->second;
}

void Renderer::addSphere(const Eigen::Vector3d &centre, double radius, Colour colour)
{
    Eigen::Matrix4f m = scaleMatrix(Eigen::Vector3d::Constant(radius));
    m.block<3, 1>(0, 3) = centre.cast<float>();
    m_items.push_back({&m_sphere, m, colour});
}

void Renderer::addCylinder(const Eigen::Vector3d &from, const Eigen::Vector3d &to, double radius,
                           Colour colour)
{
    const Eigen::Vector3d d = to - from;
    const double length = d.norm();
    if (!(length > 0) || !std::isfinite(length))
        return;
    scene::Pose pose;
    pose.position = from;
    pose.orientation = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d);
    m_items.push_back(
        {&m_cylinder, poseMatrix(pose) * scaleMatrix({radius, radius, length}), colour});
}

void Renderer::addCentredCylinder(const scene::Pose &pose, double radius, double length,
                                  Colour colour)
{
    const Eigen::Vector3d axis = pose.orientation * Eigen::Vector3d::UnitZ();
    addCylinder(pose.position - 0.5 * length * axis, pose.position + 0.5 * length * axis, radius,
                colour);
}

void Renderer::addAxes(const scene::Pose &pose, double size)
{
    const Colour colours[3] = {{1, 0, 0, 1}, {0, 0.8f, 0, 1}, {0, 0, 1, 1}};
    for (int i = 0; i < 3; ++i)
        addCylinder(pose.position, pose.toWorld(size * Eigen::Vector3d::Unit(i)), size / 40,
                    colours[i]);
}

void Renderer::addFloor(const scene::Plane &plane, const Camera &camera, const RenderStyle &style)
{
    const Eigen::Vector3d n = plane.normal.normalized();
    Eigen::Vector3d u, v;
    planeAxes(n, u, v);
    // A square as wide as the far clip distance, centred under the target.
    const Eigen::Vector3d centre = camera.target - (n.dot(camera.target) - plane.offset) * n;
    const double extent = std::max(camera.farClip, 4 * camera.distance);
    Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
    m.block<3, 1>(0, 0) = (extent * u).cast<float>();
    m.block<3, 1>(0, 1) = (extent * v).cast<float>();
    m.block<3, 1>(0, 2) = n.cast<float>();
    m.block<3, 1>(0, 3) = centre.cast<float>();
    m_floorU = u;
    m_floorV = v;
    m_floorCentre = centre;
    Item item{&m_quad, m, style.floor, 2, true};
    m_items.push_back(item);
}

void Renderer::collect(const scene::Scene &scene, const Camera &camera, const RenderStyle &style)
{
    m_items.clear();
    if (style.showFloor)
        for (const auto &plane : scene.planes)
            addFloor(plane, camera, style);
    if (style.showAxes)
        addAxes({}, style.environmentAxisSize);
    // The floor and the axes cast no shadows.
    for (Item &item : m_items)
        item.castsShadow = false;

    if (style.showBodies)
        for (const auto &body : scene.bodies) {
            if (style.isHidden(ElementKind::Body, body.id))
                continue;
            const Eigen::Matrix4f pose = poseMatrix(body.pose);
            const Colour colour = style.isSelected(ElementKind::Body, body.id)
                                      ? selectedColour(style, style.body)
                                      : style.body;
            if (body.mesh && style.showMeshes && body.vertexSphereRadius > 0) {
                for (const auto &v : body.mesh->vertices)
                    addSphere(body.pose.toWorld(v.cast<double>()), body.vertexSphereRadius, colour);
            } else if (body.mesh && style.showMeshes) {
                const MeshEntry &entry = meshFor(body.mesh, style.creaseAngleDegrees);
                m_items.push_back({&entry.gpu, pose, colour, 0, body.twoSided, style.wireframe});
                if (entry.outline.vao)
                    m_items.back().outline = &entry.outline;
            } else {
                m_items.push_back({&m_box, pose * scaleMatrix(body.placeholderSize), colour, 0,
                                   false, style.wireframe});
            }
            if (style.showBodyAxes) {
                const size_t first = m_items.size();
                addAxes(body.pose, style.bodyAxisSize);
                for (size_t i = first; i < m_items.size(); ++i)
                    m_items[i].castsShadow = false;
            }
        }

    if (style.showGeoms)
        for (const auto &geom : scene.geoms) {
            if (style.isHidden(ElementKind::Geom, geom.id))
                continue;
            const Colour colour = style.isSelected(ElementKind::Geom, geom.id)
                                      ? selectedColour(style, style.geom)
                                      : style.geom;
            switch (geom.shape) {
            case scene::GeomShape::Sphere:
                addSphere(geom.pose.position, geom.radius, colour);
                break;
            case scene::GeomShape::Capsule: {
                const Eigen::Vector3d axis = geom.pose.orientation * Eigen::Vector3d::UnitZ();
                addCentredCylinder(geom.pose, geom.radius, geom.length, colour);
                addSphere(geom.pose.position + 0.5 * geom.length * axis, geom.radius, colour);
                addSphere(geom.pose.position - 0.5 * geom.length * axis, geom.radius, colour);
                break;
            }
            case scene::GeomShape::Box:
                m_items.push_back({&m_box, poseMatrix(geom.pose) * scaleMatrix(geom.size), colour});
                break;
            }
        }

    if (style.showMuscles)
        for (const auto &muscle : scene.muscles) {
            if (style.isHidden(ElementKind::Muscle, muscle.id))
                continue;
            const bool selected = style.isSelected(ElementKind::Muscle, muscle.id);
            Colour colour = style.activationColours
                                ? activationColour(muscle.activation, style.strap.a)
                                : style.strap;
            if (selected)
                colour = selectedColour(style, colour);
            const double radius = selected ? 2 * style.strapRadius : style.strapRadius;
            for (size_t i = 0; i + 1 < muscle.path.size(); ++i) {
                addCylinder(muscle.path[i], muscle.path[i + 1], radius, colour);
                if (i > 0)
                    addSphere(muscle.path[i], radius, colour);
            }
            if (style.showWrapCylinders)
                for (const auto &c : muscle.cylinders)
                    addCentredCylinder(c.pose, c.radius, style.strapCylinderLength,
                                       style.strapCylinder);
            if (style.showMuscleForces)
                for (const auto &[point, force] : muscle.endForces)
                    addCylinder(point, point + style.strapForceScale * force,
                                style.strapForceRadius, style.strapForce);
        }

    if (style.showJoints)
        for (const auto &joint : scene.joints) {
            if (style.isHidden(ElementKind::Joint, joint.id))
                continue;
            const bool selected = style.isSelected(ElementKind::Joint, joint.id);
            const Colour colour = selected ? selectedColour(style, style.joint) : style.joint;
            const double size = style.jointAxisSize;
            const double thickness = selected ? size / 5 : size / 10;
            switch (joint.shape) {
            case scene::JointShape::Hinge:
                addCylinder(joint.anchor - size * joint.axis1, joint.anchor + size * joint.axis1,
                            thickness, colour);
                break;
            case scene::JointShape::Ball:
                addSphere(joint.anchor, thickness, colour);
                break;
            case scene::JointShape::Universal:
                addCylinder(joint.anchor - size * joint.axis1, joint.anchor + size * joint.axis1,
                            thickness, colour);
                addCylinder(joint.anchor - size * joint.axis2, joint.anchor + size * joint.axis2,
                            thickness, colour);
                break;
            case scene::JointShape::Slider:
                addCylinder(joint.end1, joint.end2, thickness, colour);
                break;
            case scene::JointShape::None:
                break;
            }
        }

    if (style.showContacts)
        for (const auto &contact : scene.contacts) {
            addSphere(contact.position, 2 * style.geomForceRadius, style.geomForce);
            if (style.showContactForces)
                addCylinder(contact.position,
                            contact.position + style.geomForceScale * contact.force,
                            style.geomForceRadius, style.geomForce);
        }

    if (style.showReporters)
        for (const auto &marker : scene.markers) {
            const ElementKind kind = elementKind(marker.kind);
            if (style.isHidden(kind, marker.id))
                continue;
            const bool selected = style.isSelected(kind, marker.id);
            const double scale = selected ? 2 : 1;
            auto colour = [&](Colour own) { return selected ? selectedColour(style, own) : own; };
            switch (marker.kind) {
            case scene::MarkerKind::Reporter:
            case scene::MarkerKind::Marker:
                addSphere(marker.position, scale * style.reporterRadius, colour(style.reporter));
                break;
            case scene::MarkerKind::DataTarget:
                addSphere(marker.position, scale * style.dataTargetRadius,
                          colour(style.dataTarget));
                break;
            case scene::MarkerKind::DataTargetCurrent:
                addSphere(marker.position, scale * style.dataTargetRadius,
                          colour(style.dataTarget));
                addAxes({marker.position, Eigen::Quaterniond::Identity()},
                        10 * style.dataTargetRadius);
                break;
            }
        }

    if (style.cursorPosition)
        addSphere(*style.cursorPosition, style.cursorRadius, style.cursor);
}

void Renderer::drawItem(const Item &item, const Eigen::Matrix4f &model, int mode)
{
    if (item.twoSided)
        m_gl.Disable(GL_CULL_FACE);
    if (item.wireframe)
        m_gl.PolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    m_gl.UniformMatrix4fv(m_uModel, 1, GL_FALSE, model.data());
    const Eigen::Matrix3f normals = normalMatrix(model);
    m_gl.UniformMatrix3fv(m_uNormalMatrix, 1, GL_FALSE, normals.data());
    const float colour[4] = {item.colour.r, item.colour.g, item.colour.b, item.colour.a};
    m_gl.Uniform4fv(m_uColour, 1, colour);
    m_gl.Uniform1i(m_uMode, mode);
    m_gl.BindVertexArray(item.mesh->vao);
    m_gl.DrawElements(GL_TRIANGLES, item.mesh->indexCount, GL_UNSIGNED_INT, nullptr);
    if (item.wireframe)
        m_gl.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    if (item.twoSided)
        m_gl.Enable(GL_CULL_FACE);
}

void Renderer::setFrameUniforms(const Camera &camera, const RenderStyle &style, int width,
                                int height)
{
    auto location = [&](const std::string &name) {
        return m_gl.GetUniformLocation(m_program, name.c_str());
    };
    auto set3 = [&](const std::string &name, const Eigen::Vector3f &value) {
        m_gl.Uniform3fv(location(name), 1, value.data());
    };
    auto setColour = [&](const char *name, const Colour &c) {
        const float rgba[4] = {c.r, c.g, c.b, c.a};
        m_gl.Uniform4fv(location(name), 1, rgba);
    };
    const Eigen::Matrix4d viewProjection =
        camera.projection(double(width) / height) * camera.view();
    const Eigen::Matrix4f vp = viewProjection.cast<float>(),
                          inverse = viewProjection.inverse().cast<float>();
    m_gl.UniformMatrix4fv(location("uViewProjection"), 1, GL_FALSE, vp.data());
    m_gl.UniformMatrix4fv(location("uInverseViewProjection"), 1, GL_FALSE, inverse.data());
    set3("uEye", camera.eye().cast<float>());
    set3("uUp", (camera.yUp ? Eigen::Vector3f::UnitY() : Eigen::Vector3f::UnitZ()));
    m_gl.Uniform1i(location("uSmooth"), style.shading == Shading::Smooth);

    const int lights = int(std::min<size_t>(style.lights.size(), 4));
    m_gl.Uniform1i(location("uLightCount"), lights);
    for (int i = 0; i < lights; ++i) {
        const Light &light = style.lights[size_t(i)];
        const std::string index = "[" + std::to_string(i) + "]";
        set3("uLightDirection" + index, lightDirection(light, camera.yUp).cast<float>());
        set3("uLightAmbient" + index, light.ambient);
        set3("uLightDiffuse" + index, light.diffuse);
        set3("uLightSpecular" + index, light.specular);
    }
    const Material &m = style.material;
    const float material[4] = {m.ambient, m.diffuse, m.specular, m.shininess};
    m_gl.Uniform4fv(location("uMaterial"), 1, material);
    m_gl.Uniform1f(location("uShadowStrength"), float(style.shadowStrength));

    setColour("uGridColour", style.floorGrid);
    set3("uGridU", m_floorU.cast<float>());
    set3("uGridV", m_floorV.cast<float>());
    m_gl.Uniform1f(location("uGridSpacing"), float(style.gridSpacing));
    set3("uFadeCentre", m_floorCentre.cast<float>());
    m_gl.Uniform2f(location("uFade"), float(style.gridFadeStart * camera.distance),
                   float(style.gridFadeEnd * camera.distance));
    m_gl.Uniform1i(location("uSky"), style.sky);
    set3("uSkyHorizon", {style.skyHorizon.r, style.skyHorizon.g, style.skyHorizon.b});
    set3("uSkyZenith", {style.skyZenith.r, style.skyZenith.g, style.skyZenith.b});
}

void Renderer::drawShadows(const scene::Scene &scene, const RenderStyle &style, bool yUp,
                           size_t opaqueItems)
{
    if (!style.shadows || !style.showFloor || style.lights.empty())
        return;
    // Each opaque, lit item flattened onto each floor along the first light, drawn as the
    // floor in shadow just in front of it: overlapping shadows do not darken twice.
    // A closed mesh's triangles facing the light and those facing away flatten onto the same
    // patch with opposite windings: culling keeps one layer (either, seen from either side).
    const Eigen::Vector3d l = lightDirection(style.lights.front(), yUp);
    m_gl.Enable(GL_POLYGON_OFFSET_FILL);
    m_gl.PolygonOffset(-1, -2);
    for (const auto &plane : scene.planes) {
        const Eigen::Vector3d n = plane.normal.normalized();
        if (n.dot(l) < 0.05)
            continue; // the light is at or below the horizon of this floor
        const Eigen::Matrix4f flatten = shadowMatrix(n, plane.offset, l);
        for (size_t i = 0; i < opaqueItems; ++i) {
            const Item &item = m_items[i];
            if (item.castsShadow && item.mode == 0 && !item.wireframe) {
                Item shadow = item;
                shadow.colour = style.floor;
                if (item.outline)
                    shadow.mesh = item.outline;
                drawItem(shadow, flatten * item.model, 4);
            }
        }
    }
    m_gl.Disable(GL_POLYGON_OFFSET_FILL);
}

void Renderer::drawSky(const Camera &camera, bool floorShown)
{
    // Where nothing has been drawn: the quad sits on the far plane, behind everything. Over a
    // floor it covers only the rows above the horizon (the camera never rolls, so the horizon
    // is a row): a software rasteriser pays for every pixel a quad covers.
    double bottom = -1;
    if (floorShown) {
        Camera unit = camera;
        unit.distance = 1;
        const Eigen::Vector3d forward = (unit.target - unit.eye()).normalized();
        const Eigen::Vector3d worldUp =
            camera.yUp ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ();
        // A ray through the row y (normalised device coordinates) is forward + y·tan(fov/2)·up:
        // level where y = −(forward·U) / (tan(fov/2) up·U).
        const double t = std::tan(camera.fieldOfViewDegrees * std::numbers::pi / 360);
        const double upness = t * camera.up().dot(worldUp);
        bottom =
            upness > 1e-9 ? -forward.dot(worldUp) / upness : (forward.dot(worldUp) > 0 ? -1 : 1);
        bottom = std::clamp(bottom - 0.01, -1.0, 1.0); // a row's overlap for the edge
        if (bottom >= 1)
            return;
    }
    Eigen::Matrix4f place = Eigen::Matrix4f::Identity();
    place(1, 1) = float((1 - bottom) / 2);
    place(1, 3) = float((1 + bottom) / 2);
    m_gl.UniformMatrix4fv(m_uModel, 1, GL_FALSE, place.data());
    m_gl.DepthMask(GL_FALSE);
    m_gl.Uniform1i(m_uMode, 3);
    m_gl.BindVertexArray(m_quad.vao);
    m_gl.DrawElements(GL_TRIANGLES, m_quad.indexCount, GL_UNSIGNED_INT, nullptr);
    m_gl.DepthMask(GL_TRUE);
}

void Renderer::draw(const scene::Scene &scene, const Camera &camera, const RenderStyle &style,
                    int width, int height)
{
    if (!m_program || width <= 0 || height <= 0)
        return;
    collect(scene, camera, style);
    // Opaque first, then the translucent ones from the most opaque (GaitSym 2014's order).
    std::stable_sort(m_items.begin(), m_items.end(),
                     [](const Item &a, const Item &b) { return a.colour.a > b.colour.a; });
    const auto firstTranslucent = size_t(
        std::find_if(m_items.begin(), m_items.end(), [](const Item &i) { return i.colour.a < 1; }) -
        m_items.begin());

    m_gl.Viewport(0, 0, width, height);
    const Colour clear = style.sky ? style.skyHorizon : style.background;
    m_gl.ClearColor(clear.r, clear.g, clear.b, style.sky ? 1 : clear.a);
    m_gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    m_gl.Enable(GL_DEPTH_TEST);
    m_gl.DepthFunc(GL_LEQUAL);
    m_gl.Enable(GL_CULL_FACE);
    m_gl.CullFace(GL_BACK);
    m_gl.FrontFace(GL_CCW);
    m_gl.Enable(GL_MULTISAMPLE);
    m_gl.UseProgram(m_program);
    setFrameUniforms(camera, style, width, height);

    for (size_t i = 0; i < firstTranslucent; ++i)
        drawItem(m_items[i], m_items[i].model, m_items[i].mode);
    drawShadows(scene, style, camera.yUp, firstTranslucent);
    if (style.sky)
        drawSky(camera, style.showFloor && !scene.planes.empty());
    if (firstTranslucent < m_items.size()) {
        m_gl.Enable(GL_BLEND);
        m_gl.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        m_gl.DepthMask(GL_FALSE);
        for (size_t i = firstTranslucent; i < m_items.size(); ++i)
            drawItem(m_items[i], m_items[i].model, m_items[i].mode);
        m_gl.DepthMask(GL_TRUE);
        m_gl.Disable(GL_BLEND);
    }
    m_gl.BindVertexArray(0);
    m_gl.UseProgram(0);
}

} // namespace gaitsym::render
