// A VkBuffer with its own memory, allocated by intent: Device (GPU-only working data), Upload
// (host writes, GPU reads) or Readback (GPU writes, host reads). Movable, not copyable.
#pragma once

#include <cstddef>
#include <cstring>
#include <span>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

namespace hs::engine {

class Context;

enum class MemoryIntent { Device, Upload, Readback };

class Buffer {
public:
  Buffer() = default;
  // `name` is the caller's name for the data; it appears in every error about the buffer
  // ("cannot allocate 200.0 MiB for 'particles': ...").
  Buffer(const Context& context, VkDeviceSize size, VkBufferUsageFlags usage, MemoryIntent intent,
         std::string name);
  ~Buffer();
  Buffer(Buffer&& other) noexcept;
  Buffer& operator=(Buffer&& other) noexcept;
  Buffer(const Buffer&) = delete;
  Buffer& operator=(const Buffer&) = delete;

  VkBuffer handle() const { return mBuffer; }
  VkDeviceSize size() const { return mSize; }
  const std::string& name() const { return mName; }
  bool hostVisible() const { return mMapped != nullptr; }

  // Host access for Upload/Readback buffers (and Device buffers that happen to be host visible).
  void write(const void* data, std::size_t bytes, std::size_t offset = 0);
  void read(void* data, std::size_t bytes, std::size_t offset = 0) const;

private:
  void release();

  const Context* mContext = nullptr;
  VkBuffer mBuffer = VK_NULL_HANDLE;
  VkDeviceMemory mMemory = VK_NULL_HANDLE;
  VkDeviceSize mSize = 0;
  void* mMapped = nullptr;
  bool mCoherent = true;
  std::string mName;
};

// Creates a Device buffer holding `data`, copied through a staging buffer (setup time only).
Buffer createDeviceBuffer(const Context& context, const void* data, std::size_t bytes,
                          VkBufferUsageFlags usage, std::string name);

template <typename T>
Buffer createDeviceBuffer(const Context& context, std::span<const T> data, VkBufferUsageFlags usage,
                          std::string name) {
  return createDeviceBuffer(context, data.data(), data.size_bytes(), usage, std::move(name));
}

// What a storage buffer may be bound as: storage, a uniform texel buffer (texelFetch), and a vertex
// buffer (the render points drawn as lines).
inline constexpr VkBufferUsageFlags kStorageUsage =
    VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT;

// A storage buffer holding `data`, refused (naming it and the limit) if it cannot be bound whole.
// An empty `data` gets one zeroed element, so a pass over nothing still has a buffer to bind.
template <typename T>
Buffer createStorageBuffer(const Context& context, const std::vector<T>& data, std::string name);

// Copies a Device buffer back to the host (test and export time only; never inside a frame).
std::vector<std::byte> readBuffer(const Context& context, const Buffer& buffer);

template <typename T>
std::vector<T> readBufferAs(const Context& context, const Buffer& buffer) {
  const std::vector<std::byte> bytes = readBuffer(context, buffer);
  std::vector<T> out(bytes.size() / sizeof(T));
  std::memcpy(out.data(), bytes.data(), out.size() * sizeof(T));
  return out;
}

// Throws if `bytes` cannot be bound as one storage buffer on this device, naming the data and the
// limit (lavapipe: maxStorageBufferRange = 128 MiB).
void checkStorageRange(const Context& context, VkDeviceSize bytes, const std::string& name);

template <typename T>
Buffer createStorageBuffer(const Context& context, const std::vector<T>& data, std::string name) {
  checkStorageRange(context, data.size() * sizeof(T), name);
  if (data.empty()) {
    const T none{};
    return createDeviceBuffer(context, std::span<const T>(&none, 1), kStorageUsage, std::move(name));
  }
  return createDeviceBuffer(context, std::span<const T>(data), kStorageUsage, std::move(name));
}

} // namespace hs::engine

namespace hs::engine {
// Overwrites the start of a Device buffer with `bytes` of `data` through a staging buffer (setup
// and test time only).
void uploadBuffer(const Context& context, Buffer& buffer, const void* data, std::size_t bytes);
} // namespace hs::engine
