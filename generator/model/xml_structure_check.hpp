// A lexical check of an XML document's structure before TinyXML parses it. TinyXML's parser
// recurses once per nested element (100 000 nested elements overflow an 8 MB stack: a crash with
// nothing on stderr), takes quadratic time in the depth, and reports an unterminated element, an
// unclosed comment or a bad character reference without a line ("Error reading Element value.").
// This check runs in one linear pass without recursion and turns each of those into a located
// InputError.
#pragma once

#include <string>

#include "model/input_error.hpp"

namespace dyngen::model {

/// The deepest element nesting accepted (a URDF needs 4: robot > link > inertial > origin; vendor
/// files with Gazebo extensions about 8).
constexpr int kMaxXmlDepth = 64;

/// Throws InputError (naming `file`, line and column) for: an empty document, elements nested
/// deeper than kMaxXmlDepth, a tag, comment, CDATA section, processing instruction or DOCTYPE that
/// is not terminated, an end tag that does not match the open element, an element still open at
/// the end of the file, and a malformed entity or character reference.
void check_xml_structure(const std::string& text, const std::string& file);

}  // namespace dyngen::model
