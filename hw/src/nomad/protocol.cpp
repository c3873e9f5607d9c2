#include "cohort/hw/nomad/protocol.hpp"

#include <algorithm>
#include <array>

namespace cohort::hw::nomad {
namespace {

struct Entry {
  Code code;
  std::string_view name;
};

constexpr std::array kCodes{
    Entry{Code::ac, "ac"},           Entry{Code::sp, "sp"},           Entry{Code::pr, "pr"},
    Entry{Code::pa, "pa"},           Entry{Code::vm, "vm"},           Entry{Code::ct, "ct"},
    Entry{Code::gs, "gs"},           Entry{Code::nak, "nak"},         Entry{Code::st, "st"},
    Entry{Code::lp, "lp"},           Entry{Code::tk, "tk"},           Entry{Code::dp, "dp"},
    Entry{Code::zr, "zr"},           Entry{Code::conf_ir, "conf_ir"}, Entry{Code::conf_sn, "conf_sn"},
    Entry{Code::conf_cp, "conf_cp"}, Entry{Code::conf_ls, "conf_ls"}, Entry{Code::conf_tm, "conf_tm"},
    Entry{Code::get_ir, "get_ir"},   Entry{Code::get_sn, "get_sn"},   Entry{Code::get_rc, "get_rc"},
    Entry{Code::get_rv, "get_rv"},   Entry{Code::get_ra, "get_ra"},   Entry{Code::get_cp, "get_cp"},
    Entry{Code::get_ls, "get_ls"},   Entry{Code::setup_ls, "setup_ls"}, Entry{Code::get_bp, "get_bp"},
    Entry{Code::conf_sg, "conf_sg"}, Entry{Code::get_sg, "get_sg"},   Entry{Code::da, "da"},
    Entry{Code::ws, "ws"},           Entry{Code::conf_ser, "conf_ser"}, Entry{Code::mv, "mv"},
    Entry{Code::special, "special"},
};

constexpr auto kCodeList = [] {
  std::array<Code, kCodes.size()> codes{};
  for (std::size_t i = 0; i < kCodes.size(); ++i) codes[i] = kCodes[i].code;
  return codes;
}();

}  // namespace

std::span<const Code> all_codes() { return kCodeList; }

std::string_view name(Code code) {
  for (const auto& e : kCodes)
    if (e.code == code) return e.name;
  return "?";
}

std::optional<Code> code_of(std::uint8_t type) {
  for (const auto& e : kCodes)
    if (static_cast<std::uint8_t>(e.code) == type) return e.code;
  return std::nullopt;
}

std::optional<Code> code_named(std::string_view text) {
  const auto it = std::find_if(kCodes.begin(), kCodes.end(), [&](const Entry& e) { return e.name == text; });
  if (it == kCodes.end()) return std::nullopt;
  return it->code;
}

}  // namespace cohort::hw::nomad
