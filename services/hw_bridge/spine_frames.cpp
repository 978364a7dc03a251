#include "services/hw_bridge/spine_frames.hpp"

#include <cstring>

namespace tvmpc::hw {

uint32_t XorChecksum(const uint32_t* words, std::size_t n_words) {
  uint32_t sum = 0;
  for (std::size_t i = 0; i < n_words; ++i) sum ^= words[i];
  return sum;
}

void SwapBytePairs(uint8_t* bytes, std::size_t n) {
  for (std::size_t i = 0; i + 1 < n; i += 2) {
    const uint8_t tmp = bytes[i];
    bytes[i] = bytes[i + 1];
    bytes[i + 1] = tmp;
  }
}

namespace {

// Copy a frame struct to words, set the last word to the XOR of the others, swap to wire order.
template <class Frame, std::size_t kWords>
void PackFrame(const Frame& frame, uint8_t* out) {
  uint32_t words[kWords];
  std::memcpy(words, &frame, sizeof(words));
  words[kWords - 1] = XorChecksum(words, kWords - 1);
  std::memcpy(out, words, sizeof(words));
  SwapBytePairs(out, sizeof(words));
}

template <class Frame, std::size_t kWords>
bool UnpackFrame(const uint8_t* in, Frame* out) {
  uint8_t bytes[kWords * 4];
  std::memcpy(bytes, in, sizeof(bytes));
  SwapBytePairs(bytes, sizeof(bytes));
  uint32_t words[kWords];
  std::memcpy(words, bytes, sizeof(words));
  std::memcpy(out, words, sizeof(words));
  return XorChecksum(words, kWords - 1) == words[kWords - 1];
}

}  // namespace

void PackSpineCommand(const SpineCommand& command, uint8_t out[kSpineCommandBytes]) {
  PackFrame<SpineCommand, kSpineCommandWords>(command, out);
}
void PackSpineData(const SpineData& data, uint8_t out[kSpineDataBytes]) {
  PackFrame<SpineData, kSpineDataWords>(data, out);
}
bool UnpackSpineCommand(const uint8_t in[kSpineCommandBytes], SpineCommand* out) {
  return UnpackFrame<SpineCommand, kSpineCommandWords>(in, out);
}
bool UnpackSpineData(const uint8_t in[kSpineDataBytes], SpineData* out) {
  return UnpackFrame<SpineData, kSpineDataWords>(in, out);
}

}  // namespace tvmpc::hw
