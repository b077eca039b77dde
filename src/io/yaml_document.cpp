// The one way every YAML input file is read (subject, parameters and truth files): text
// checks first, then the document count with yaml-cpp's event parser, then the document.
#include "io/yaml_document.hpp"

#include <yaml-cpp/eventhandler.h>

#include <sstream>

#include <fmt/format.h>

#include "io/input_error.hpp"
#include "io/text_file.hpp"

namespace armfit {

int line_of(const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  return m.is_null() ? 0 : m.line + 1;
}

std::string quote_text(std::string_view s) {
  constexpr std::size_t max_len = 40;
  std::string out = "\"";
  for (std::size_t i = 0; i < s.size() && i < max_len; ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20 || c == 0x7f) {
      out += fmt::format("\\x{:02x}", c);
    } else {
      out += static_cast<char>(c);
    }
  }
  if (s.size() > max_len) out += "...";
  return out + "\"";
}

std::string describe(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null: return "no value";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Scalar: return quote_text(n.Scalar());
    case YAML::NodeType::Undefined: break;
  }
  return "nothing";
}

namespace {

/// Where each document's first node starts, from yaml-cpp's event parser: the number of
/// documents without building them, stopping at the second one.
class DocumentStarts : public YAML::EventHandler {
 public:
  struct Stop {};  // thrown to stop the parser at the second document's first node
  std::vector<YAML::Mark> first_node;  ///< per document seen
  bool in_document = false;

  void OnDocumentStart(const YAML::Mark&) override { in_document = true; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t) override { node(m); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { node(m); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t, const std::string&) override { node(m); }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    node(m);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    node(m);
  }
  void OnMapEnd() override {}

 private:
  void node(const YAML::Mark& m) {
    if (!in_document) return;
    in_document = false;
    first_node.push_back(m);
    if (first_node.size() == 2) throw Stop{};
  }
};

}  // namespace

YAML::Node parse_yaml_map(std::string_view bytes, const std::string& name) {
  if (bytes.find_first_not_of(" \t\r\n") == std::string_view::npos) {
    throw InputError(name, 0, "", "file is empty");
  }
  // Before yaml-cpp sees it: UTF-8 text only.
  const std::string text(checked_utf8_text(bytes, name));
  const auto invalid = [&](const YAML::Mark& mark, const std::string& what) {
    return InputError(name, mark.is_null() ? 0 : mark.line + 1, "", "invalid YAML: " + what);
  };
  // First the documents' structure with the event parser, never YAML::LoadAll: yaml-cpp
  // 0.7 does not consume a ',' that begins a document, so LoadAll returns an endless series
  // of empty documents (",", "--- ,", "&a ,": found by fuzzing, tests/fuzz/regressions/
  // subject/). Such a document's first node has the position of the next one's.
  DocumentStarts starts;
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    while (parser.HandleNextDocument(starts)) {
    }
  } catch (const DocumentStarts::Stop&) {
  } catch (const YAML::ParserException& e) {
    throw invalid(e.mark, e.msg);
  } catch (const YAML::Exception& e) {
    throw InputError(name, 0, "", std::string("invalid YAML: ") + e.what());
  }
  if (starts.first_node.size() == 2) {
    const YAML::Mark& second = starts.first_node[1];
    if (second.pos == starts.first_node[0].pos) {
      throw invalid(second, "unexpected ',' (a separator outside a [...] list or {...} map)");
    }
    throw InputError(name, second.line + 1, "", "more than one YAML document (a second '---')");
  }
  YAML::Node doc;
  try {
    doc = YAML::Load(text);  // the one document
  } catch (const YAML::ParserException& e) {
    throw invalid(e.mark, e.msg);
  } catch (const YAML::Exception& e) {
    throw InputError(name, 0, "", std::string("invalid YAML: ") + e.what());
  }
  if (starts.first_node.empty() || doc.IsNull()) {
    throw InputError(name, 0, "", "file is empty (only comments)");
  }
  if (!doc.IsMap()) {
    throw InputError(name, line_of(doc), "",
                     fmt::format("expected a map of keys at the top level, got {}", describe(doc)));
  }
  return doc;
}

YAML::Node read_yaml_map_file(const std::filesystem::path& file) {
  return parse_yaml_map(read_text_file(file), file.string());
}

}  // namespace armfit
