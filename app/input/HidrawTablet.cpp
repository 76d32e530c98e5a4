// The hidraw backend: a /dev/hidrawN node read with read(), its report descriptor fetched with the
// HIDIOCGRDESCSIZE/HIDIOCGRDESC ioctls. The kernel driver stays attached (the desktop keeps its
// pointer), and every report the device sends arrives here too, with the report ID as first byte
// when the descriptor uses IDs.
#include <fcntl.h>
#include <linux/hidraw.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>

#include "TabletDevice.h"

namespace hs::app::input {

namespace {

constexpr std::size_t kReadBuffer = 4096 + 1; // the largest report hidraw delivers, with its ID

std::string systemError(const std::string& what) { return what + ": " + std::strerror(errno); }

class Fd {
public:
  explicit Fd(int fd) : mFd(fd) {}
  ~Fd() {
    if (mFd >= 0) ::close(mFd);
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return mFd; }

private:
  int mFd;
};

class HidrawTablet final : public TabletDevice {
public:
  HidrawTablet(const std::filesystem::path& node, const TabletOptions& options)
      : mFd(openNode(node)), mNode(node.string()), mStart(std::chrono::steady_clock::now()) {
    int size = 0;
    if (::ioctl(mFd.get(), HIDIOCGRDESCSIZE, &size) < 0) throw TabletError(systemError(mNode + ": HIDIOCGRDESCSIZE"));
    if (size <= 0 || size > HID_MAX_DESCRIPTOR_SIZE)
      throw TabletError(mNode + ": report descriptor size " + std::to_string(size) + " out of range");
    hidraw_report_descriptor rd{};
    rd.size = static_cast<uint32_t>(size);
    if (::ioctl(mFd.get(), HIDIOCGRDESC, &rd) < 0) throw TabletError(systemError(mNode + ": HIDIOCGRDESC"));
    mDescriptor.assign(rd.value, rd.value + size);

    hidraw_devinfo info{};
    if (::ioctl(mFd.get(), HIDIOCGRAWINFO, &info) == 0) {
      mVendor = static_cast<uint16_t>(info.vendor);
      mProduct = static_cast<uint16_t>(info.product);
    }
    char name[256] = {};
    if (::ioctl(mFd.get(), HIDIOCGRAWNAME(sizeof name - 1), name) > 0) mName = name;

    HidDescriptor parsed;
    try {
      parsed = parseHidDescriptor(mDescriptor);
      const PenReportDecoder probe(parsed, [](const std::string&) {});
    } catch (const std::exception& e) {
      throw TabletError(mNode + ": " + e.what());
    }
    if (options.vendorId && mVendor != *options.vendorId) throw TabletError(mNode + ": another vendor");
    if (options.productId && mProduct != *options.productId) throw TabletError(mNode + ": another product");

    if (options.fullReportingMode) {
      const int fd = mFd.get();
      switchToFullReporting(
          mVendor, parsed,
          [fd](std::span<const uint8_t> report) -> std::optional<std::string> {
            std::vector<uint8_t> data(report.begin(), report.end());
            if (::ioctl(fd, HIDIOCSFEATURE(data.size()), data.data()) < 0) return systemError("HIDIOCSFEATURE");
            return std::nullopt;
          },
          options.log);
    }
    mBuffer.resize(kReadBuffer);
  }

  const std::vector<uint8_t>& reportDescriptor() const override { return mDescriptor; }
  std::string name() const override { return "hidraw " + mNode + (mName.empty() ? "" : " (" + mName + ")"); }
  uint16_t vendorId() const override { return mVendor; }
  uint16_t productId() const override { return mProduct; }

  ReadStatus read(RawReport& out, int timeoutMs) override {
    if (mLost) return ReadStatus::DeviceLost;
    pollfd p{mFd.get(), POLLIN, 0};
    const int ready = ::poll(&p, 1, std::max(timeoutMs, 0));
    if (ready < 0) return errno == EINTR ? ReadStatus::Timeout : lose(systemError("poll"));
    if (ready == 0) return ReadStatus::Timeout;
    if ((p.revents & POLLIN) == 0) return lose("the node hung up"); // POLLHUP/POLLERR: unplugged
    const ssize_t n = ::read(mFd.get(), mBuffer.data(), mBuffer.size());
    if (n < 0) {
      if (errno == EINTR || errno == EAGAIN) return ReadStatus::Timeout;
      return lose(systemError("read"));
    }
    if (n == 0) return lose("end of file");
    out.time = std::chrono::duration<double>(std::chrono::steady_clock::now() - mStart).count();
    out.bytes.assign(mBuffer.begin(), mBuffer.begin() + n);
    return ReadStatus::Report;
  }

private:
  static int openNode(const std::filesystem::path& node) {
    // Read-write for the mode switch's feature report; read-only is enough to follow the pen.
    int fd = ::open(node.c_str(), O_RDWR | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0 && errno == EACCES) fd = ::open(node.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0)
      throw TabletError(systemError(node.string()) +
                        (errno == EACCES ? " (install app/input/70-hairsketch-tablet.rules, see docs/tablet.md)" : ""));
    return fd;
  }

  ReadStatus lose(const std::string& why) {
    logTablet(nullptr, name() + ": " + why + "; the tablet is gone");
    mLost = true;
    return ReadStatus::DeviceLost;
  }

  Fd mFd;
  std::string mNode;
  std::string mName;
  std::vector<uint8_t> mDescriptor;
  uint16_t mVendor = 0, mProduct = 0;
  std::chrono::steady_clock::time_point mStart;
  std::vector<uint8_t> mBuffer;
  bool mLost = false;
};

} // namespace

std::unique_ptr<TabletDevice> openHidrawTablet(const std::filesystem::path& node, const TabletOptions& options) {
  auto tablet = std::make_unique<HidrawTablet>(node, options);
  logTablet(options.log, "using " + tablet->name());
  return tablet;
}

std::unique_ptr<TabletDevice> openFirstHidrawTablet(const TabletOptions& options) {
  std::vector<std::filesystem::path> nodes;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator("/dev", ec))
    if (entry.path().filename().string().rfind("hidraw", 0) == 0) nodes.push_back(entry.path());
  std::sort(nodes.begin(), nodes.end());
  std::string rejected;
  for (const auto& node : nodes) {
    try {
      return openHidrawTablet(node, options);
    } catch (const std::exception& e) {
      rejected += std::string("\n  ") + e.what();
    }
  }
  throw TabletError("no hidraw node with a pen found" + (nodes.empty() ? std::string(" (no /dev/hidraw* nodes)") : rejected));
}

} // namespace hs::app::input
