#include "HairRenderer.h"

#include <stdexcept>

#include "Context.h"
#include "HairBuffers.h"
#include "HairLayout.h"
#include "Mesh.h"
#include "Scene.h"
#include "hair_shared.h"
#include "spirv/hair_frag.h"
#include "spirv/hair_vert.h"
#include "spirv/head_frag.h"
#include "spirv/head_vert.h"

namespace hs::app {

RenderStyle styleOf(const compute::Scene& scene) {
  RenderStyle style;
  style.rootColor = scene.render.rootColor;
  style.tipColor = scene.render.tipColor;
  style.skinColor = scene.render.skinColor;
  style.background = scene.render.background;
  return style;
}

namespace {

constexpr VkDescriptorType kStorage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
constexpr VkDescriptorType kUniform = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;

const engine::BufferBinding kHeadBindings[] = {{gpu::kBindingRenderCamera, kUniform},
                                               {gpu::kBindingRenderShading, kUniform},
                                               {gpu::kBindingHeadPositions, kStorage},
                                               {gpu::kBindingHeadNormals, kStorage}};
const engine::BufferBinding kHairBindings[] = {{gpu::kBindingRenderCamera, kUniform},
                                               {gpu::kBindingRenderShading, kUniform},
                                               {gpu::kBindingRenderPointsIn, kStorage},
                                               {gpu::kBindingRenderStrands, kStorage}};

std::vector<glm::vec4> toVec4(const std::vector<glm::vec3>& v, float w) {
  std::vector<glm::vec4> out;
  out.reserve(v.size());
  for (const glm::vec3& p : v) out.emplace_back(p, w);
  return out;
}

engine::GraphicsPipelineDesc pipelineDesc(std::span<const std::uint32_t> vert, std::span<const std::uint32_t> frag,
                                          std::span<const engine::BufferBinding> bindings,
                                          VkSampleCountFlagBits samples) {
  engine::GraphicsPipelineDesc desc;
  desc.vertexSpirv = vert;
  desc.fragmentSpirv = frag;
  desc.bindings = bindings;
  desc.samples = samples;
  desc.colorFormat = engine::OffscreenTarget::kColorFormat;
  desc.depthFormat = engine::OffscreenTarget::kDepthFormat;
  return desc;
}

engine::GraphicsPipelineDesc headDesc(VkSampleCountFlagBits samples) {
  auto desc = pipelineDesc(head_vert_spv, head_frag_spv, kHeadBindings, samples);
  // Heads are wound counter-clockwise seen from outside (Head.h), and so they are in the
  // framebuffer: Camera::projection()'s y flip undoes Vulkan's downward framebuffer y.
  desc.cullMode = VK_CULL_MODE_BACK_BIT;
  return desc;
}

engine::GraphicsPipelineDesc hairDesc(VkSampleCountFlagBits samples) {
  auto desc = pipelineDesc(hair_vert_spv, hair_frag_spv, kHairBindings, samples);
  desc.pushConstantBytes = sizeof(gpu::HairDrawPush);
  desc.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_STRIP;
  desc.blend = true;
  return desc;
}

} // namespace

HairRenderer::HairRenderer(const engine::Context& context, const compute::Mesh& headMesh,
                           std::span<const HairSource> hair, std::uint32_t width, std::uint32_t height,
                           VkSampleCountFlagBits samples, bool keepBackground)
    : HairRenderer(context, DrawnHead{headMesh.simplified(kMaxHeadTriangles)}, hair, width, height, samples,
                   keepBackground) {}

HairRenderer::HairRenderer(const engine::Context& context, const DrawnHead& drawn, std::span<const HairSource> hair,
                           std::uint32_t width, std::uint32_t height, VkSampleCountFlagBits samples,
                           bool keepBackground)
    : mContext(context), mTarget(context, width, height, samples, keepBackground),
      mHeadIndexCount(static_cast<std::uint32_t>(drawn.mesh.indices.size())),
      mCamera(context, sizeof(gpu::CameraGpu), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, engine::MemoryIntent::Upload,
              "camera"),
      mShading(context, sizeof(gpu::HairShadingGpu), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
               engine::MemoryIntent::Upload, "shading"),
      mHeadPositions(engine::createDeviceBuffer(context, std::span<const glm::vec4>(toVec4(drawn.mesh.positions, 1.0f)),
                                                VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "head positions")),
      mHeadNormals(engine::createDeviceBuffer(context, std::span<const glm::vec4>(toVec4(drawn.mesh.normals, 0.0f)),
                                              VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "head normals")),
      mHeadIndices(engine::createDeviceBuffer(context, std::span<const std::uint32_t>(drawn.mesh.indices),
                                              VK_BUFFER_USAGE_INDEX_BUFFER_BIT, "head indices")),
      mHeadPipeline(context, headDesc(mTarget.samples())), mHairPipeline(context, hairDesc(mTarget.samples())),
      mHeadSet(context, mHeadPipeline.setLayout(),
               std::initializer_list<engine::BoundBuffer>{{kHeadBindings[0], &mCamera},
                                                          {kHeadBindings[1], &mShading},
                                                          {kHeadBindings[2], &mHeadPositions},
                                                          {kHeadBindings[3], &mHeadNormals}}) {
  if (drawn.mesh.normals.size() != drawn.mesh.positions.size())
    throw std::invalid_argument("head mesh has no normals");
  mHair.reserve(hair.size());
  for (const HairSource& source : hair) mHair.push_back(hairSet(source));
}

HairRenderer::HairSet HairRenderer::hairSet(const HairSource& source) const {
  HairSet hair{engine::DescriptorSet(mContext, mHairPipeline.setLayout(),
                                     std::initializer_list<engine::BoundBuffer>{
                                         {kHairBindings[0], &mCamera},
                                         {kHairBindings[1], &mShading},
                                         {kHairBindings[2], &source.buffers->renderPoints},
                                         {kHairBindings[3], &source.buffers->strands}}),
               {},
               source.firstStrand};
  const compute::HairLayout& layout = *source.layout;
  hair.draws.reserve(layout.wisps.size());
  for (const gpu::WispGpu& w : layout.wisps) {
    const std::uint32_t renderPoints = layout.strands[w.firstStrand].renderPointCount;
    hair.draws.push_back({2 * renderPoints, w.strandCount, w.firstStrand});
  }
  return hair;
}

void HairRenderer::setLiveHair(const compute::HairBuffers* hair, const compute::HairLayout* layout) {
  mLive.reset();
  if (hair && layout) mLive.emplace(hairSet({layout, hair}));
}

void HairRenderer::record(VkCommandBuffer cmd, const compute::Camera& camera, const RenderStyle& style,
                          const std::function<void(VkCommandBuffer)>& overlay) {
  compute::Camera view = camera;
  view.width = static_cast<int>(mTarget.width());
  view.height = static_cast<int>(mTarget.height());
  const glm::mat4 projection = view.projection();
  gpu::CameraGpu cam{};
  cam.viewProjection = projection * view.view();
  cam.eye = glm::vec4(view.eye, 1.0f);
  cam.lightDir = glm::vec4(glm::normalize(style.lightDirection), 0.0f);
  cam.viewport = glm::vec2(static_cast<float>(view.width), static_cast<float>(view.height));
  cam.focalPixels = std::abs(projection[1][1]) * 0.5f * static_cast<float>(view.height);
  mCamera.write(&cam, sizeof(cam));

  gpu::HairShadingGpu shading{};
  shading.rootColor = glm::vec4(style.rootColor, 1.0f);
  shading.tipColor = glm::vec4(style.tipColor, 1.0f);
  shading.skinColor = glm::vec4(style.skinColor, 1.0f);
  shading.specularPower = 80.0f;
  shading.specularStrength = 0.6f;
  shading.secondaryShift = 0.12f;
  shading.opacity = style.opacity;
  mShading.write(&shading, sizeof(shading));

  const float clear[4] = {style.background.r, style.background.g, style.background.b, 1.0f};
  mTarget.beginRendering(cmd, clear);

  VkDescriptorSet set = mHeadSet.handle();
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, mHeadPipeline.pipeline());
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, mHeadPipeline.layout(), 0, 1, &set, 0, nullptr);
  vkCmdBindIndexBuffer(cmd, mHeadIndices.handle(), 0, VK_INDEX_TYPE_UINT32);
  vkCmdDrawIndexed(cmd, mHeadIndexCount, 1, 0, 0, 0);

  for (const HairSet& hair : mHair) recordHair(cmd, hair);
  if (mTarget.keepable()) {
    // The background without the live hair; the live hair drawn over it as recordLiveOver() will.
    if (overlay) overlay(cmd);
    mTarget.endRendering(cmd);
    mTarget.keepBackground(cmd);
    if (mLive) recordLiveOver(cmd);
    return;
  }
  if (mLive) recordHair(cmd, *mLive);
  if (overlay) overlay(cmd);
  mTarget.endRendering(cmd);
}

void HairRenderer::recordHair(VkCommandBuffer cmd, const HairSet& hair) const {
  const VkDescriptorSet set = hair.set.handle();
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, mHairPipeline.pipeline());
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, mHairPipeline.layout(), 0, 1, &set, 0, nullptr);
  const gpu::HairDrawPush push{hair.firstStrand, 0, 0, 0};
  vkCmdPushConstants(cmd, mHairPipeline.layout(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                     sizeof(push), &push);
  for (const WispDraw& draw : hair.draws) vkCmdDraw(cmd, draw.vertexCount, draw.strandCount, 0, draw.firstStrand);
}

void HairRenderer::recordLiveOver(VkCommandBuffer cmd) {
  if (!mTarget.hasBackground()) throw std::logic_error("HairRenderer::recordLiveOver: no background was kept");
  mTarget.beginRenderingOver(cmd);
  if (mLive) recordHair(cmd, *mLive);
  mTarget.endRendering(cmd);
}

} // namespace hs::app
