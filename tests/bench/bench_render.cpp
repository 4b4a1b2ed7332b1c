// SPDX-License-Identifier: GPL-3.0-or-later
// bench_render: milliseconds per frame drawn offscreen through OSMesa (draw and read-back) in
// two looks, GaitSym 2014's flat one and the default (smooth shading, shadows, sky), frames of
// the two alternating in one run, with their ratio; the time to build a Scene snapshot, and
// the time to load a model's meshes. Prints figures; never fails on speed. Usage: bench_render
// [model.xml ...] [--frames N] [--size WxH]
// [--csv FILE]
#include "Bounds.h"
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
    std::printf("%-14s %8s %10s %12s %12s %12s %8s\n", "model", "meshes", "mesh_load_s", "scene_ms",
                "flat_ms", "full_ms", "ratio");
    std::string rows = "model,meshes,triangles,mesh_load_s,scene_ms,frame_ms,width,height,"
                       "look,ratio_to_flat\n";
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

        // The command line's default framing (the model fills most of the picture), from the
        // front left and a little above.
        render::Camera camera;
        camera.fieldOfViewDegrees = 30;
        camera.azimuthDegrees = 30;
        camera.elevationDegrees = 10;
        camera.yUp = first.yUp;
        render::frameBox(camera, render::sceneBounds(first, render::RenderStyle()),
                         double(width) / height);
        camera.tracking = render::Tracking::Follow;
        const render::RenderStyle looks[2] = {render::RenderStyle::gaitsym2014(),
                                              render::RenderStyle()};
        const char *lookNames[2] = {"flat", "full"};
        // The first frame of each look uploads the meshes; it is not counted.
        for (const auto &style : looks)
            renderer->render(first, camera.tracked(first), style, width, height);
        std::vector<double> sceneMs, frameMs[2];
        for (int f = 0; f < frames && !sim.shouldQuit(); ++f) {
            for (int s = 0; s < 100 && !sim.shouldQuit(); ++s)
                sim.step();
            const auto sceneStart = std::chrono::steady_clock::now();
            const scene::Scene s = builder.build();
            sceneMs.push_back(1000 * since(sceneStart));
            for (int look = 0; look < 2; ++look) {
                const auto frameStart = std::chrono::steady_clock::now();
                const QImage image =
                    renderer->render(s, camera.tracked(s), looks[look], width, height);
                frameMs[look].push_back(1000 * since(frameStart));
                if (image.isNull())
                    return 1;
            }
        }
        const std::string name = QFileInfo(QString::fromStdString(path)).fileName().toStdString();
        const double flat = median(frameMs[0]), full = median(frameMs[1]);
        std::printf("%-14s %8zu %10.3f %12.3f %12.1f %12.1f %8.2f\n", name.c_str(), cache.size(),
                    loadSeconds, median(sceneMs), flat, full, full / flat);
        for (int look = 0; look < 2; ++look) {
            char row[256];
            std::snprintf(row, sizeof row, "%s,%zu,%lld,%.4f,%.4f,%.2f,%d,%d,%s,%.3f\n",
                          name.c_str(), cache.size(), triangles, loadSeconds, median(sceneMs),
                          median(frameMs[look]), width, height, lookNames[look],
                          median(frameMs[look]) / flat);
            rows += row;
        }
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
