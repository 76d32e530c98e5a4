// Compiled with compute/model's include path only: the model's own headers are there.
#include "Scene.h"

int main() { return hs::compute::Scene{}.version == hs::compute::kSceneVersion ? 0 : 1; }
