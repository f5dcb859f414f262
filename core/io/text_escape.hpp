#pragma once
// Escaping of free text (scenario names, method names, file names) for the formats the
// reports are written in, so a name never changes the structure of the file around it.
// One function per format; every writer of that format uses it.
#include <string>
#include <string_view>

namespace sfgm {

// One CSV text field by RFC 4180: quoted when it holds a comma, a double quote, CR, LF or a
// Unicode line or paragraph separator (or starts or ends with a space), a double quote
// doubled inside the quotes. A text that would start a spreadsheet formula (first character
// = + - @, tab or CR) gets a leading ' (OWASP's advice against CSV injection). For text
// cells only: numbers are written as they are, so a negative number stays a number.
std::string csv_field(std::string_view text);

// Text or attribute content in XML/SVG: & < > " ' as entities; control characters other
// than tab, LF and CR (which XML 1.0 forbids) as U+FFFD.
std::string xml_text(std::string_view text);

// One cell of a Markdown table, or any inline Markdown text: | and \ backslash-escaped so
// the row keeps its columns; [ ] ` backslash-escaped so no link, image or code span starts;
// < > & as entities so no HTML passes; line breaks, other control characters and the
// Unicode line separators as spaces.
std::string markdown_cell(std::string_view text);

// A Markdown code span showing `text` literally: fenced by one backtick more than the
// longest run of backticks inside; control characters as spaces. Includes the fences.
std::string markdown_code(std::string_view text);

// A relative link target (a file name) for Markdown's (...): every byte other than
// letters, digits and - . _ ~ / percent-encoded, so no ) > or space ends it early.
std::string markdown_link_target(std::string_view file);

}  // namespace sfgm
