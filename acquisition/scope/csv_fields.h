#pragma once
// Field splitting, number parsing and unit prefixes for oscilloscope CSV text.
// Everything here is allocation-free on the data path (string_views into the line).
#include <string>
#include <string_view>
#include <vector>

namespace spud::acq {

// Splits `line` at `delim` into `out` (cleared first). `quotes` strips one pair of
// double quotes around a field and keeps delimiters inside quotes (header rows only:
// data rows never contain quotes, and skipping the check keeps the data path fast).
void splitFields(std::string_view line, char delim, std::vector<std::string_view>& out, bool quotes = false);

// Removes leading and trailing spaces and tabs.
std::string_view trim(std::string_view s);

enum class NumberStatus { Ok, Empty, NotANumber };

// Parses a number as scopes write it: leading/trailing blanks, a leading '+',
// E-notation with any exponent width, "nan", "inf", "-inf", "9.9E37"; with
// `decimalComma` the ',' is the decimal separator. Empty fields give Empty.
NumberStatus parseNumber(std::string_view field, bool decimalComma, double& value);

// Convenience for header values: true and `value` set when `field` is a number.
bool tryNumber(std::string_view field, double& value, bool decimalComma = false);

// Scale from a unit as written to SI: "V", "Volt", "mV", "uV", "(mV)", "s", "Second",
// "ms", "us", "uS", "ns", "S" (capital S = seconds in GW Instek files). `siUnit` gets
// "V" or "s" (or "" when unknown, with scale 1). Case matters for the prefix only
// (m = milli, M = mega).
double unitScale(std::string_view unit, std::string& siUnit);

// Parses a value with a unit suffix such as "100.00uS", "8.00mV", "1.498kHz", "10X";
// false when there is no leading number. `siUnit` as for unitScale ("Hz" for Hz).
bool parseValueWithUnit(std::string_view text, double& value, std::string& siUnit);

// Lower-case copy (ASCII).
std::string lower(std::string_view s);

// Maps a vendor channel title to "CH<n>": "1" -> CH1, "CH2" -> CH2, "Channel A" -> CH1,
// "CH1_Voltage(mV)" -> CH1, "C3" -> CH3; anything else is returned unchanged.
std::string canonicalChannelName(std::string_view title);

}  // namespace spud::acq
