#pragma once
// The escaping functions live in core/io/text_escape.hpp (core/learn writes tables too).
#include "core/io/text_escape.hpp"
