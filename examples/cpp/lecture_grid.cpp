// SPDX-License-Identifier: Apache-2.0
// Renders the lecture's sphere grid and prints why one pixel of its n = 27 highlight has its
// colour. Build: see CMakeLists.txt beside this file.
#include <cstdio>
#include <exception>

#include <illum/illum.h>

int main() {
    try {
        illum::SceneDocument grid = illum::SceneDocument::lecture();
        grid.set("materials.n27-ks050.ks", "0.6");  // as --set materials.n27-ks050.ks=0.6

        illum::RenderSettings settings;
        settings.width = 960;
        settings.height = 540;
        settings.aovs = {"specular"};
        const illum::Rendering r = grid.render(settings);
        const float* p = r.image.at(628, 418);
        std::printf("rendered %dx%d in %.1f ms; pixel (628, 418) = (%.4f, %.4f, %.4f)\n",
                    r.image.width, r.image.height, 1e3 * r.seconds, p[0], p[1], p[2]);
        std::printf("its specular term alone: %.4f\n", r.aovs.front().second.at(628, 418)[0]);

        std::printf("%s", grid.explainText(628, 418, 960, 540).c_str());
    } catch (const illum::Error& e) {
        std::fprintf(stderr, "%s\n", e.what());  // file:line:col: error: ...
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 1;
    }
    return 0;
}
