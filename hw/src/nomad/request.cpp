#include "cohort/hw/nomad/request.hpp"

#include <algorithm>

namespace cohort::hw::nomad {
namespace {

bool is_get(Code c) {
  const auto v = static_cast<std::uint8_t>(c);
  return v >= static_cast<std::uint8_t>(Code::get_ir) && v <= static_cast<std::uint8_t>(Code::get_sg);
}

bool axes_code(Code c) {
  return c == Code::ac || c == Code::sp || c == Code::pr || c == Code::pa || c == Code::vm;
}

bool baud_ok(std::int32_t baud) { return baud == 4800 || baud == 9600 || baud == 19200 || baud == 38400; }

}  // namespace

RequestShape shape_of(Code code) {
  if (axes_code(code)) return {3, false, false, false, "T S R"};
  switch (code) {
    case Code::dp: return {2, false, false, false, "X Y"};
    case Code::da: return {2, false, false, false, "STEER TURRET"};
    case Code::conf_tm: return {1, false, false, false, "SECONDS"};
    case Code::conf_cp: return {1, false, false, false, "MODE"};
    case Code::conf_sn: return {1, true, false, false, "RATE_4MS [SONAR...]"};
    case Code::conf_ir: return {1, true, false, false, "HISTORY [IR...]"};
    case Code::ws: return {4, false, false, false, "T S R TIMEOUT_S"};
    case Code::conf_ls: return {5, false, false, false, "MODE THRESHOLD WIDTH NUM_DATA PROCESSING"};
    case Code::conf_ser: return {2, false, false, false, "PORT BAUD"};
    case Code::mv: return {6, false, false, false, "T_MODE T S_MODE S R_MODE R"};
    case Code::tk: return {0, false, true, false, "TEXT"};
    case Code::special:
    case Code::ct: return {0, false, false, true, "[BYTE...]"};
    default: return {0, false, false, false, ""};
  }
}

bool make_request(Code code, std::span<const std::int32_t> args, std::string_view text, Request* out,
                  std::string* error) {
  auto fail = [&](const std::string& why) {
    if (error) *error = std::string(name(code)) + ": " + why;
    return false;
  };
  if (code == Code::nak) return fail("a base's reply, not a command");
  const RequestShape shape = shape_of(code);
  Request r;
  r.code = code;
  if (shape.takes_text) {
    if (!args.empty()) return fail("takes text, not numbers");
    if (text.size() > kMaxRequestBytes) return fail("text longer than " + std::to_string(kMaxRequestBytes) + " bytes");
    std::copy(text.begin(), text.end(), r.bytes.begin());
    r.byte_count = text.size();
    *out = r;
    return true;
  }
  const std::size_t fixed = shape.values;
  if (args.size() < fixed || (!shape.takes_order && !shape.takes_bytes && args.size() != fixed))
    return fail("takes " + std::string(shape.words.empty() ? "no values" : shape.words) + ", got " +
                std::to_string(args.size()) + " values");
  auto in_byte = [](std::int32_t v) { return v >= 0 && v <= 255; };
  auto in_s16 = [](std::int32_t v) { return v >= -32767 && v <= 32767; };
  if (code == Code::mv) {
    for (std::size_t i = 0; i < 3; ++i) {
      if (args[2 * i] < 0 || args[2 * i] > 3) return fail("a mode is 0 ignore, 1 velocity, 2 relative or 3 limp");
      if (!in_s16(args[2 * i + 1])) return fail("a value is within +-32767");
      r.modes[i] = static_cast<MoveMode>(args[2 * i]);
      r.values[i] = args[2 * i + 1];
    }
    *out = r;
    return true;
  }
  for (std::size_t i = 0; i < fixed; ++i) r.values[i] = args[i];
  const bool byte_values = code == Code::conf_tm || code == Code::conf_cp || code == Code::conf_sn ||
                           code == Code::conf_ir || code == Code::ws;
  for (std::size_t i = 0; i < fixed; ++i) {
    if (code == Code::conf_ser && i == 1) {
      if (!baud_ok(args[i])) return fail("the base takes 4800, 9600, 19200 or 38400 baud");
    } else if (code == Code::conf_ser || byte_values) {
      if (!in_byte(args[i])) return fail("a value is a byte, 0 to 255");
    } else if (!in_s16(args[i])) {
      return fail("a value is within +-32767");
    }
  }
  const auto rest = args.subspan(fixed);
  if (shape.takes_order) {
    if (rest.size() > kOrderSlots) return fail("an order has at most 16 sensors");
    for (const auto v : rest)
      if (v < 0 || v >= static_cast<std::int32_t>(kOrderSlots)) return fail("a sensor is 0 to 15");
  }
  if (shape.takes_bytes) {
    if (rest.size() > kMaxRequestBytes) return fail("at most " + std::to_string(kMaxRequestBytes) + " bytes");
    for (const auto v : rest)
      if (!in_byte(v)) return fail("a byte is 0 to 255");
  }
  for (const auto v : rest) r.bytes[r.byte_count++] = static_cast<std::uint8_t>(v);
  *out = r;
  return true;
}

EncodedPacket encode_request(const Request& r) {
  Packet p;
  p.type = static_cast<std::uint8_t>(r.code);
  PayloadWriter w(p);
  auto byte = [](std::int32_t v) { return static_cast<std::uint8_t>(std::clamp(v, 0, 255)); };
  const Code c = r.code;
  if (axes_code(c)) {
    for (int i = 0; i < 3; ++i) w.s16(r.values[static_cast<std::size_t>(i)]);
  } else if (c == Code::dp || c == Code::da) {
    w.s16(r.values[0]);
    w.s16(r.values[1]);
  } else if (c == Code::conf_tm || c == Code::conf_cp) {
    w.u8(byte(r.values[0]));
  } else if (c == Code::conf_sn || c == Code::conf_ir) {
    w.u8(byte(r.values[0]));
    for (std::size_t i = 0; i < kOrderSlots; ++i) w.u8(i < r.byte_count ? r.bytes[i] : kOrderEnd);
  } else if (c == Code::ws) {
    for (std::size_t i = 0; i < 4; ++i) w.u8(byte(r.values[i]));
  } else if (c == Code::conf_ls) {
    for (std::size_t i = 0; i < 5; ++i) w.s16(r.values[i]);
  } else if (c == Code::conf_ser) {
    w.u8(byte(r.values[0]));
    w.s16(r.values[1] / 100);
  } else if (c == Code::mv) {
    for (std::size_t i = 0; i < 3; ++i) {
      w.u8(static_cast<std::uint8_t>(r.modes[i]));
      w.s16(r.values[i]);
    }
  } else if (c == Code::tk || c == Code::special || c == Code::ct) {
    w.bytes(r.byte_view());
  }
  return encode_packet(p);
}

bool parse_request(const Packet& packet, Request* out) {
  const auto code = code_of(packet.type);
  if (!code || *code == Code::nak) return false;
  Request r;
  r.code = *code;
  PayloadReader in(packet.data());
  const Code c = *code;
  if (axes_code(c)) {
    for (std::size_t i = 0; i < 3; ++i) r.values[i] = in.s16();
  } else if (c == Code::dp || c == Code::da) {
    r.values[0] = in.s16();
    r.values[1] = in.s16();
  } else if (c == Code::conf_tm || c == Code::conf_cp) {
    r.values[0] = in.u8();
  } else if (c == Code::conf_sn || c == Code::conf_ir) {
    r.values[0] = in.u8();
    bool ended = false;
    for (std::size_t i = 0; i < kOrderSlots; ++i) {
      const std::uint8_t s = in.u8();
      if (s == kOrderEnd) ended = true;
      else if (ended || s >= kOrderSlots) return false;  // a sensor after the end, or none such
      else r.bytes[r.byte_count++] = s;
    }
  } else if (c == Code::ws) {
    for (std::size_t i = 0; i < 4; ++i) r.values[i] = in.u8();
  } else if (c == Code::conf_ls) {
    for (std::size_t i = 0; i < 5; ++i) r.values[i] = in.s16();
  } else if (c == Code::conf_ser) {
    r.values[0] = in.u8();
    r.values[1] = in.s16() * 100;
  } else if (c == Code::mv) {
    for (std::size_t i = 0; i < 3; ++i) {
      const std::uint8_t mode = in.u8();
      if (mode > 3) return false;
      r.modes[i] = static_cast<MoveMode>(mode);
      r.values[i] = in.s16();
    }
  } else if (c == Code::tk || c == Code::special || c == Code::ct) {
    if (packet.payload_size > kMaxRequestBytes) return false;
    while (in.remaining() > 0) r.bytes[r.byte_count++] = in.u8();
  } else if (!is_get(c) && c != Code::gs && c != Code::st && c != Code::lp && c != Code::zr) {
    return false;
  }
  if (!in.done()) return false;
  *out = r;
  return true;
}

Request vm(std::int32_t translation, std::int32_t steering, std::int32_t turret) {
  Request r;
  r.code = Code::vm;
  r.values = {translation, steering, turret, 0, 0};
  return r;
}

Request ac(std::int32_t translation, std::int32_t steering, std::int32_t turret) {
  Request r = vm(translation, steering, turret);
  r.code = Code::ac;
  return r;
}

Request sp(std::int32_t translation, std::int32_t steering, std::int32_t turret) {
  Request r = vm(translation, steering, turret);
  r.code = Code::sp;
  return r;
}

Request conf_tm(std::uint8_t seconds) {
  Request r;
  r.code = Code::conf_tm;
  r.values[0] = seconds;
  return r;
}

Request conf_sn(std::uint8_t rate_4ms, std::span<const std::uint8_t> order) {
  Request r;
  r.code = Code::conf_sn;
  r.values[0] = rate_4ms;
  for (const auto s : order)
    if (r.byte_count < kOrderSlots) r.bytes[r.byte_count++] = s;
  return r;
}

Request dp(std::int32_t x, std::int32_t y) {
  Request r;
  r.code = Code::dp;
  r.values[0] = x;
  r.values[1] = y;
  return r;
}

Request da(std::int32_t steering, std::int32_t turret) {
  Request r = dp(steering, turret);
  r.code = Code::da;
  return r;
}

Request simple(Code code) {
  Request r;
  r.code = code;
  return r;
}

}  // namespace cohort::hw::nomad
