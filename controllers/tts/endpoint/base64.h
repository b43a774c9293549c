#pragma once
// Standard base64 (RFC 4648, with padding), for images in data: URLs of chat requests.

#include <cstdint>
#include <string>
#include <vector>

namespace tts::endpoint {

std::string Base64Encode(const std::vector<uint8_t>& bytes);

}  // namespace tts::endpoint
