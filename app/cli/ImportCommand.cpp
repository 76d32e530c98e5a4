#include "ImportCommand.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <iostream>
#include <stdexcept>

#include "Head.h"
#include "PreparedScene.h"
#include "Scene.h"
#include "SceneFile.h"

namespace hs::app {

namespace {

compute::HeadDesc headDesc(const ImportOptions& options) {
  std::string extension = options.head.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  compute::HeadDesc head;
  if (extension == ".obj") head.kind = compute::HeadDesc::Kind::Obj;
  else if (extension == ".ply") head.kind = compute::HeadDesc::Kind::Ply;
  else
    throw std::invalid_argument("--head: expected a head mesh ending in .obj or .ply, got \"" + options.head.string() + "\"");
  head.path = options.head;
  head.scale = options.groomOptions.scale;
  head.up = options.groomOptions.up;
  head.front = options.groomOptions.front;
  return head;
}

// A view of the whole head from the front, a little above eye level.
compute::Camera frontCamera(const compute::Head& head) {
  const compute::Bounds bounds = head.mesh().bounds();
  const float size = std::max({bounds.extent().x, bounds.extent().y, bounds.extent().z});
  compute::Camera camera;
  camera.target = bounds.center();
  const float distance = 0.75f * size / std::tan(0.5f * glm::radians(camera.fovYDegrees)) + 0.5f * size;
  camera.eye = camera.target + distance * glm::normalize(glm::vec3(0.35f, 0.15f, 1.0f));
  camera.nearPlane = 0.02f * distance;
  camera.farPlane = 10.0f * distance;
  return camera;
}

} // namespace

int runImport(const ImportOptions& options) {
  const compute::StrandSet strands = compute::readGroomFile(options.groom);
  compute::Scene scene;
  scene.head = headDesc(options);
  const std::unique_ptr<compute::Head> head = compute::loadHead(scene.head);
  compute::GroomImportReport report;
  try {
    scene.wisps = compute::importGroom(strands, *head, options.groomOptions, report);
  } catch (const compute::ImportError& e) { // name the groom file it came from
    throw compute::ImportError(options.groom.string() + ": " + e.what());
  }
  scene.render.camera = frontCamera(*head);
  scene.physics.enabled = true;

  std::cout << "groom: " << options.groom.string() << " (" << report.strandsRead << " strands, "
            << strands.points.size() << " points)\n"
            << "head: " << head->description() << "\n"
            << "imported: " << report.strandsImported << " strands in " << report.wisps << " wisps (largest "
            << report.largestWisp << " strands)\n"
            << "roots snapped onto the head: " << report.snapped << " (largest move " << report.largestSnap
            << " scene units)\n";
  if (report.tooShort) std::cout << "skipped: " << report.tooShort << " strands of fewer than 2 points\n";
  if (report.resampled)
    std::cout << "resampled: " << report.resampled << " strands of more than 64 points, to 64 points\n";
  if (!report.farRoots.empty()) {
    std::cout << "skipped: " << report.farRoots.size() << " strands whose roots are more than "
              << options.groomOptions.maxRootDistance << " scene units from the head:";
    for (std::size_t i = 0; i < report.farRoots.size() && i < 10; ++i)
      std::cout << " strand " << report.farRoots[i].strand << " (" << report.farRoots[i].distance << ")";
    std::cout << (report.farRoots.size() > 10 ? " ...\n" : "\n");
  }
  // Everything the scene will need later, checked before it is written.
  compute::prepareScene(scene, options.out.string());
  compute::saveScene(scene, options.out);
  std::cout << "scene: " << options.out.string() << "\n";
  return 0;
}

} // namespace hs::app
