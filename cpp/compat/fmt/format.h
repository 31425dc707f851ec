// Compatibility shim for Debian's liblammps-dev headers (LAMMPS 29 Sep 2021).
//
// Those headers include "fmt/format.h" and name fmt::make_args_checked, which LAMMPS's bundled
// fmt 7 has but Debian's fmt 9 removed. This header sits first on the include path, includes the
// real fmt and declares the template so the headers parse. Only the plain std::string overloads
// of Error::all/one/warning and utils::logmesg may be called: the formatting overloads live in
// liblammps under fmt's v7_lmp namespace and do not link against fmt 9.
#pragma once
#include_next <fmt/format.h>

namespace fmt {
template <typename... Args, typename S>
inline auto make_args_checked(const S &, const Args &...args)
    -> decltype(fmt::make_format_args(args...))
{
  return fmt::make_format_args(args...);
}
}    // namespace fmt
