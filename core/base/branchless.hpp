#pragma once
// Conditions combined without branches: `as_bit(a) & as_bit(b)` evaluates both sides and
// lets the compiler use flags and masks where `a && b` would jump, which pays off where the
// outcome is unpredictable (a scan's beams). The casts keep clang's
// -Wbitwise-instead-of-logical quiet, since `bool & bool` is meant here.

namespace sfgm {

constexpr unsigned as_bit(bool condition) { return condition ? 1u : 0u; }

}  // namespace sfgm
