#pragma once
/// Numbers read from text, the one way every Cohort tool reads them: the languages'
/// lexers and parsers (CNL, CDL, ODL, CMDL, personality files) and the tools' command
/// lines. Decimal only, on std::from_chars: an optional sign, digits with an optional
/// point, an optional exponent ("2", "-0.5", ".5", "5.", "1e3"); never hex, "inf" or
/// "nan"; always the whole text, so blanks before or after are refused. Set-up code
/// only, never the control loop.

#include <cstdint>
#include <string_view>

namespace cohort::support {

/// Whether a number may start with '+' ("+1.5"). A '-' is always allowed.
enum class PlusSign { allowed, refused };

/// Whether `word` is meant as a number: a digit first, or a sign and/or a point before
/// a digit ("50", "-200", "+1.5", ".5", "-.5"; also malformed ones such as "3x", which
/// then fail to parse). How ODL and CMDL tell numbers from names.
bool looks_numeric(std::string_view word);

/// The whole of `text` as a finite decimal number in `*out`. False, with `*out`
/// untouched, for an empty text, anything left over, another spelling (hex, "inf",
/// "nan"), a value out of range, or a '+' that `plus` refuses.
bool parse_finite_number(std::string_view text, double* out, PlusSign plus = PlusSign::allowed);

/// The whole of `text` as a whole number in base 10 in `*out`: an optional sign, then
/// digits. False, with `*out` untouched, otherwise or when out of range.
bool parse_whole_number(std::string_view text, long long* out, PlusSign plus = PlusSign::allowed);

/// The whole of `text` as a whole number from 0 in base 10 in `*out`: digits only (or a
/// '+' first when `plus` allows it). False, with `*out` untouched, otherwise or when it
/// does not fit in 64 bits.
bool parse_whole_number(std::string_view text, std::uint64_t* out, PlusSign plus = PlusSign::allowed);

}  // namespace cohort::support
