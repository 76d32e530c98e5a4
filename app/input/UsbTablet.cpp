// The libusb backend: finds a HID interface whose report descriptor has a pen, detaches the kernel
// driver, claims the interface, reads the report descriptor with GET_DESCRIPTOR, switches the mode
// where the tablet needs it, and reads input reports from the interrupt-in endpoint (polled, with a
// timeout). Whatever it took (claim, detach, handle, context) is given back in reverse order when
// the device is closed or when opening fails half-way.
// libusb.h declares zero-sized arrays, which -Wpedantic reports in every file that includes it.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpedantic"
#include <libusb.h>
#pragma GCC diagnostic pop

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "TabletDevice.h"

namespace hs::app::input {

namespace {

constexpr unsigned kControlTimeoutMs = 1000;
constexpr uint8_t kHidSetReport = 0x09;
constexpr uint16_t kHidFeatureReport = 3;
constexpr int kMinReadBuffer = 64;
// bmRequestType of a standard request to an interface (in) and a class request to one (out).
constexpr uint8_t kStandardInterfaceIn = static_cast<uint8_t>(LIBUSB_ENDPOINT_IN) |
                                         static_cast<uint8_t>(LIBUSB_REQUEST_TYPE_STANDARD) |
                                         static_cast<uint8_t>(LIBUSB_RECIPIENT_INTERFACE);
constexpr uint8_t kClassInterfaceOut = static_cast<uint8_t>(LIBUSB_ENDPOINT_OUT) |
                                       static_cast<uint8_t>(LIBUSB_REQUEST_TYPE_CLASS) |
                                       static_cast<uint8_t>(LIBUSB_RECIPIENT_INTERFACE);

std::string usbError(const char* call, int code) {
  return std::string(call) + ": " + libusb_error_name(code);
}

std::string hex4(uint16_t v) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "%04x", v);
  return buf;
}

struct ContextDeleter {
  void operator()(libusb_context* c) const { libusb_exit(c); }
};
using ContextPtr = std::unique_ptr<libusb_context, ContextDeleter>;

// An opened device with one interface claimed; the destructor releases the claim, re-attaches the
// kernel driver it detached and closes the handle.
class ClaimedInterface {
public:
  ClaimedInterface(libusb_device* device, int interfaceNumber) : mInterface(interfaceNumber) {
    if (const int r = libusb_open(device, &mHandle); r != 0) {
      mHandle = nullptr;
      throw TabletError(usbError("libusb_open", r) +
                        (r == LIBUSB_ERROR_ACCESS ? " (install app/input/70-hairsketch-tablet.rules, see docs/tablet.md)" : ""));
    }
    const int active = libusb_kernel_driver_active(mHandle, mInterface);
    if (active == 1) {
      if (const int r = libusb_detach_kernel_driver(mHandle, mInterface); r != 0) {
        libusb_close(mHandle);
        throw TabletError(usbError("libusb_detach_kernel_driver", r));
      }
      mDetached = true;
    }
    if (const int r = libusb_claim_interface(mHandle, mInterface); r != 0) {
      giveBack();
      throw TabletError(usbError("libusb_claim_interface", r));
    }
    mClaimed = true;
  }
  ~ClaimedInterface() { giveBack(); }
  ClaimedInterface(const ClaimedInterface&) = delete;
  ClaimedInterface& operator=(const ClaimedInterface&) = delete;

  libusb_device_handle* handle() const { return mHandle; }
  int interfaceNumber() const { return mInterface; }

private:
  void giveBack() {
    if (!mHandle) return;
    if (mClaimed) libusb_release_interface(mHandle, mInterface);
    // After an unplug these fail with LIBUSB_ERROR_NO_DEVICE, which leaves nothing to restore.
    if (mDetached) libusb_attach_kernel_driver(mHandle, mInterface);
    libusb_close(mHandle);
    mHandle = nullptr;
    mClaimed = mDetached = false;
  }

  libusb_device_handle* mHandle = nullptr;
  int mInterface;
  bool mClaimed = false;
  bool mDetached = false;
};

struct HidInterface {
  int number = 0;
  uint16_t reportDescriptorLength = 0;
  uint8_t inEndpoint = 0;
  int maxPacket = 0;
};

// The HID class descriptor (type 0x21) among an interface's extra descriptors names the report
// descriptor's length: bLength, bDescriptorType, bcdHID(2), bCountryCode, bNumDescriptors, then
// (bDescriptorType, wDescriptorLength) pairs.
std::optional<uint16_t> reportDescriptorLength(const libusb_interface_descriptor& alt) {
  const unsigned char* extra = alt.extra;
  const int length = alt.extra_length;
  for (int pos = 0; pos + 2 <= length && extra[pos] >= 2; pos += extra[pos]) {
    const int bLength = extra[pos];
    if (pos + bLength > length) break;
    if (extra[pos + 1] != LIBUSB_DT_HID || bLength < 9) continue;
    const int count = extra[pos + 5];
    for (int i = 0; i < count && pos + 6 + 3 * i + 3 <= pos + bLength; ++i) {
      const int at = pos + 6 + 3 * i;
      if (extra[at] == LIBUSB_DT_REPORT)
        return static_cast<uint16_t>(extra[at + 1] | (extra[at + 2] << 8));
    }
  }
  return std::nullopt;
}

std::vector<HidInterface> hidInterfaces(const libusb_config_descriptor& config) {
  std::vector<HidInterface> out;
  for (int i = 0; i < config.bNumInterfaces; ++i) {
    const libusb_interface& iface = config.interface[i];
    if (iface.num_altsetting < 1) continue;
    const libusb_interface_descriptor& alt = iface.altsetting[0];
    if (alt.bInterfaceClass != LIBUSB_CLASS_HID) continue;
    HidInterface h;
    h.number = alt.bInterfaceNumber;
    h.reportDescriptorLength = reportDescriptorLength(alt).value_or(0);
    for (int e = 0; e < alt.bNumEndpoints; ++e) {
      const libusb_endpoint_descriptor& ep = alt.endpoint[e];
      if ((ep.bEndpointAddress & LIBUSB_ENDPOINT_DIR_MASK) == LIBUSB_ENDPOINT_IN &&
          (ep.bmAttributes & LIBUSB_TRANSFER_TYPE_MASK) == LIBUSB_TRANSFER_TYPE_INTERRUPT) {
        h.inEndpoint = ep.bEndpointAddress;
        h.maxPacket = ep.wMaxPacketSize;
        break;
      }
    }
    out.push_back(h);
  }
  return out;
}

class UsbTablet final : public TabletDevice {
public:
  UsbTablet(ContextPtr context, std::unique_ptr<ClaimedInterface> claim, const HidInterface& iface,
            std::vector<uint8_t> descriptor, std::size_t longestReport, uint16_t vendor, uint16_t product,
            std::string name)
      : mContext(std::move(context)), mClaim(std::move(claim)), mEndpoint(iface.inEndpoint),
        mDescriptor(std::move(descriptor)), mVendor(vendor), mProduct(product), mName(std::move(name)),
        mStart(std::chrono::steady_clock::now()) {
    mBuffer.resize(std::max<std::size_t>({static_cast<std::size_t>(iface.maxPacket), longestReport,
                                          static_cast<std::size_t>(kMinReadBuffer)}));
  }
  ~UsbTablet() override {
    mClaim.reset(); // before the context it belongs to
    mContext.reset();
  }

  const std::vector<uint8_t>& reportDescriptor() const override { return mDescriptor; }
  std::string name() const override { return mName; }
  uint16_t vendorId() const override { return mVendor; }
  uint16_t productId() const override { return mProduct; }

  ReadStatus read(RawReport& out, int timeoutMs) override {
    if (mLost) return ReadStatus::DeviceLost;
    int transferred = 0;
    const int r = libusb_interrupt_transfer(mClaim->handle(), mEndpoint, mBuffer.data(),
                                            static_cast<int>(mBuffer.size()), &transferred,
                                            static_cast<unsigned>(std::max(timeoutMs, 1)));
    if (r == 0 && transferred > 0) {
      out.time = std::chrono::duration<double>(std::chrono::steady_clock::now() - mStart).count();
      out.bytes.assign(mBuffer.begin(), mBuffer.begin() + transferred);
      return ReadStatus::Report;
    }
    if (r == 0 || r == LIBUSB_ERROR_TIMEOUT || r == LIBUSB_ERROR_INTERRUPTED) return ReadStatus::Timeout;
    if (r == LIBUSB_ERROR_OVERFLOW) { // a report longer than any the descriptor declares
      logTablet(nullptr, "a report overflowed the " + std::to_string(mBuffer.size()) + "-byte buffer; dropped");
      return ReadStatus::Timeout;
    }
    if (r == LIBUSB_ERROR_PIPE && !mClearedHalt) { // a stalled endpoint: clear it once and go on
      mClearedHalt = true;
      if (libusb_clear_halt(mClaim->handle(), mEndpoint) == 0) return ReadStatus::Timeout;
    }
    logTablet(nullptr, mName + ": " + usbError("libusb_interrupt_transfer", r) + "; the tablet is gone");
    mLost = true;
    return ReadStatus::DeviceLost;
  }

private:
  ContextPtr mContext;
  std::unique_ptr<ClaimedInterface> mClaim;
  uint8_t mEndpoint;
  std::vector<uint8_t> mDescriptor;
  uint16_t mVendor, mProduct;
  std::string mName;
  std::chrono::steady_clock::time_point mStart;
  std::vector<uint8_t> mBuffer;
  bool mLost = false;
  bool mClearedHalt = false;
};

} // namespace

std::unique_ptr<TabletDevice> openUsbTablet(const TabletOptions& options) {
  libusb_context* raw = nullptr;
  if (const int r = libusb_init(&raw); r != 0) throw TabletError(usbError("libusb_init", r));
  ContextPtr context(raw);

  libusb_device** list = nullptr;
  const ssize_t count = libusb_get_device_list(context.get(), &list);
  if (count < 0) throw TabletError(usbError("libusb_get_device_list", static_cast<int>(count)));
  struct ListGuard {
    libusb_device** l;
    ~ListGuard() { libusb_free_device_list(l, 1); }
  } guard{list};

  std::vector<std::string> rejected;
  for (ssize_t d = 0; d < count; ++d) {
    libusb_device* device = list[d];
    libusb_device_descriptor dd{};
    if (libusb_get_device_descriptor(device, &dd) != 0) continue;
    if (options.vendorId && dd.idVendor != *options.vendorId) continue;
    if (options.productId && dd.idProduct != *options.productId) continue;
    libusb_config_descriptor* config = nullptr;
    if (libusb_get_active_config_descriptor(device, &config) != 0 || !config) continue;
    const std::vector<HidInterface> interfaces = hidInterfaces(*config);
    libusb_free_config_descriptor(config);

    const std::string deviceName = hex4(dd.idVendor) + ":" + hex4(dd.idProduct) + " (bus " +
                                   std::to_string(libusb_get_bus_number(device)) + " device " +
                                   std::to_string(libusb_get_device_address(device)) + ")";
    for (const HidInterface& iface : interfaces) {
      const std::string where = deviceName + " interface " + std::to_string(iface.number);
      if (iface.inEndpoint == 0 || iface.reportDescriptorLength == 0) {
        rejected.push_back(where + ": no interrupt-in endpoint or report descriptor");
        continue;
      }
      try {
        auto claim = std::make_unique<ClaimedInterface>(device, iface.number);
        std::vector<uint8_t> descriptor(iface.reportDescriptorLength);
        const int got = libusb_control_transfer(
            claim->handle(), kStandardInterfaceIn,
            LIBUSB_REQUEST_GET_DESCRIPTOR, static_cast<uint16_t>(LIBUSB_DT_REPORT << 8),
            static_cast<uint16_t>(iface.number), descriptor.data(), iface.reportDescriptorLength, kControlTimeoutMs);
        if (got < 0) throw TabletError(usbError("GET_DESCRIPTOR (report)", got));
        descriptor.resize(static_cast<std::size_t>(got));
        const HidDescriptor parsed = parseHidDescriptor(descriptor);
        const PenReportDecoder probe(parsed, [](const std::string&) {}); // throws when there is no pen
        std::size_t longest = 0;
        for (const auto& entry : parsed.inputs) longest = std::max(longest, entry.second.byteLength());

        if (options.fullReportingMode) {
          libusb_device_handle* h = claim->handle();
          const int number = iface.number;
          switchToFullReporting(
              dd.idVendor, parsed,
              [h, number](std::span<const uint8_t> report) -> std::optional<std::string> {
                std::vector<uint8_t> data(report.begin(), report.end());
                const int r = libusb_control_transfer(
                    h, kClassInterfaceOut, kHidSetReport,
                    static_cast<uint16_t>((kHidFeatureReport << 8) | data[0]), static_cast<uint16_t>(number),
                    data.data(), static_cast<uint16_t>(data.size()), kControlTimeoutMs);
                if (r < 0) return usbError("SET_REPORT (feature)", r);
                return std::nullopt;
              },
              options.log);
        }
        logTablet(options.log, "using USB tablet " + where);
        return std::make_unique<UsbTablet>(std::move(context), std::move(claim), iface, std::move(descriptor),
                                           longest, dd.idVendor, dd.idProduct, "USB " + where);
      } catch (const std::exception& e) { // the claim, if any, was given back on the way out
        rejected.push_back(where + ": " + e.what());
      }
    }
  }
  std::string message = "no USB tablet with a pen found";
  if (rejected.empty()) message += " (no HID interface matched)";
  for (const std::string& r : rejected) message += "\n  " + r;
  throw TabletError(message);
}

} // namespace hs::app::input
