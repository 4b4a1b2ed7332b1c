// bench_render: milliseconds per frame drawn offscreen through OSMesa (draw and read-back),
// the time to build a Scene snapshot, and the time to load a model's meshes. Prints figures;
// never fails on speed. Usage: bench_render [model.xml ...] [--frames N] [--size WxH]
// [--csv FILE]
#include "Camera.h"
#include "OffscreenRenderer.h"
#include "config/ModelDescription.h"
#include "scene/SceneBuilder.h"
#include "sim/Simulation.h"

#include <QFile>
#include <QFileInfo>
#include <QSysInfo>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>

using namespace gaitsym;

namespace {

double since(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v.empty() ? 0 : v[v.size() / 2];
}

} // namespace

int main(int argc, char **argv)
{
    std::vector<std::string> models;
    int frames = 30, width = 1280, height = 720;
    std::string csv;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--frames" && i + 1 < argc)
            frames = std::max(1, std::atoi(argv[++i]));
        else if (a == "--size" && i + 1 < argc)
            std::sscanf(argv[++i], "%dx%d", &width, &height);
        else if (a == "--csv" && i + 1 < argc)
            csv = argv[++i];
        else
            models.push_back(a);
    }
    if (models.empty())
        models.push_back(GAITSYM_RESOURCE_DIR "/examples/walker/hopper.xml");

    std::string error;
    auto renderer = render::OffscreenRenderer::create(error);
    if (!renderer) {
        std::cerr << "bench_render: " << error << "\n";
        return 1;
    }
    std::printf("%s, %dx%d, %d frames per model\n", renderer->renderer().description().c_str(),
                width, height, frames);
    std::printf("%-14s %8s %10s %12s %12s %10s\n", "model", "meshes", "mesh_load_s", "scene_ms",
                "frame_ms", "fps");
    std::string rows = "model,meshes,triangles,mesh_load_s,scene_ms,frame_ms,width,height\n";
    for (const auto &path : models) {
        ModelDescription model = parseModelFile(path, ParseOptions());
        if (model.diagnostics.hasErrors()) {
            std::cerr << model.diagnostics.formatAll();
            return 1;
        }
        Simulation sim(model, SimulationOptions());
        MeshCache cache;
        const auto loadStart = std::chrono::steady_clock::now();
        SceneBuilder builder(sim, SceneBuilderOptions(), &cache);
        const double loadSeconds = since(loadStart);
        long long triangles = 0;
        scene::Scene first = builder.build();
        for (const auto &b : first.bodies)
            if (b.mesh)
                triangles += (long long)b.mesh->triangles.size();

        render::Camera camera;
        camera.distance = 8;
        camera.fieldOfViewDegrees = 30;
        camera.nearClip = 0.1;
        camera.azimuthDegrees = 30;
        camera.elevationDegrees = 10;
        camera.tracking = render::Tracking::Follow;
        render::RenderStyle style;
        // The first frame uploads the meshes; it is not counted.
        renderer->render(first, camera.tracked(first), style, width, height);
        std::vector<double> sceneMs, frameMs;
        for (int f = 0; f < frames && !sim.shouldQuit(); ++f) {
            for (int s = 0; s < 100 && !sim.shouldQuit(); ++s)
                sim.step();
            const auto sceneStart = std::chrono::steady_clock::now();
            const scene::Scene s = builder.build();
            sceneMs.push_back(1000 * since(sceneStart));
            const auto frameStart = std::chrono::steady_clock::now();
            const QImage image = renderer->render(s, camera.tracked(s), style, width, height);
            frameMs.push_back(1000 * since(frameStart));
            if (image.isNull())
                return 1;
        }
        const std::string name = QFileInfo(QString::fromStdString(path)).fileName().toStdString();
        std::printf("%-14s %8zu %10.3f %12.3f %12.1f %10.1f\n", name.c_str(), cache.size(),
                    loadSeconds, median(sceneMs), median(frameMs), 1000 / median(frameMs));
        char row[256];
        std::snprintf(row, sizeof row, "%s,%zu,%lld,%.4f,%.4f,%.2f,%d,%d\n", name.c_str(),
                      cache.size(), triangles, loadSeconds, median(sceneMs), median(frameMs), width,
                      height);
        rows += row;
    }
    if (!csv.empty()) {
        QFile f(QString::fromStdString(csv));
        if (!f.open(QIODevice::WriteOnly))
            return 1;
        f.write(("# " + QSysInfo::prettyProductName().toStdString() + ", " +
                 QSysInfo::currentCpuArchitecture().toStdString() + ", " +
                 renderer->renderer().description() + "\n" + rows)
                    .c_str());
    }
    return 0;
}
