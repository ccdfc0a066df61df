#include "handexo/base/XmlModel.h"

#include <tinyxml2.h>

#include <filesystem>
#include <set>
#include <sstream>

#include "handexo/base/AtomicFile.h"
#include "handexo/base/InputFile.h"

namespace handexo {

namespace fs = std::filesystem;

namespace {

constexpr const char* kRootTag = "handexo";
constexpr const char* kIncludeTag = "include";
constexpr const char* kSetTag = "set";

class Reader {
public:
    Reader(const Registry& registry, ModelSpec& out, Diagnostics& diagnostics)
        : m_registry(registry), m_out(out), m_diagnostics(diagnostics) {}

    void readFile(const std::string& path, const SourceLocation& includedFrom) {
        const bool included = !includedFrom.file.empty();
        std::error_code ec;
        const fs::path canonical = fs::weakly_canonical(fs::absolute(path), ec);
        for (const auto& open : m_stack) {
            if (open == canonical) {
                m_diagnostics.error(includedFrom, "include", "",
                                    "include cycle: '" + path + "' is already being read");
                return;
            }
        }
        const ReadLimits& limits = readLimits();
        if (int(m_stack.size()) > limits.maxIncludeDepth) {
            m_diagnostics.error(
                includedFrom, "include", "",
                "includes nest deeper than " + std::to_string(limits.maxIncludeDepth) +
                    " files (HANDEXO_MAX_INCLUDE_DEPTH); not reading '" + path + "'");
            return;
        }
        std::string text;
        try {
            text = readInputFile(path, limits.maxModelBytes, "HANDEXO_MAX_MODEL_BYTES",
                                 includedFrom, included ? "included file" : "model file");
        } catch (const InputError& e) {
            for (const auto& d : e.diagnostics()) {
                Diagnostic named = d;
                if (included) named.componentType = "include";
                m_diagnostics.error(named);
            }
            return;
        }
        m_stack.push_back(canonical);
        if (const IncludeFormat* format = foreignFormat(path))
            readForeign(*format, path);
        else
            readText(text, path);
        m_stack.pop_back();
    }

    void readText(const std::string& xml, const std::string& file) {
        tinyxml2::XMLDocument doc;
        if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS) {
            // tinyxml2's text repeats the name and line; keep what follows them
            std::string detail = doc.ErrorStr() ? doc.ErrorStr() : "";
            const auto cut = detail.find(": ", detail.find("Line number="));
            detail = cut == std::string::npos ? "" : " (" + detail.substr(cut + 2) + ")";
            m_diagnostics.error({file, doc.ErrorLineNum()}, "", "",
                                std::string("malformed XML: ") + doc.ErrorName() + detail);
            return;
        }
        const tinyxml2::XMLElement* root = doc.RootElement();
        if (!root || std::string(root->Name()) != kRootTag) {
            m_diagnostics.error(
                {file, root ? root->GetLineNum() : 1}, "", "",
                std::string("the root element must be <") + kRootTag + " version=\"1\">");
            return;
        }
        const char* version = root->Attribute("version");
        if (!version) {
            m_diagnostics.error({file, root->GetLineNum()}, kRootTag, "",
                                "missing required attribute 'version' (this build reads version " +
                                    std::to_string(kModelFileVersion) + ")");
        } else if (std::string(version) != std::to_string(kModelFileVersion)) {
            m_diagnostics.error({file, root->GetLineNum()}, kRootTag, "",
                                std::string("unsupported file version '") + version +
                                    "' (this build reads version " +
                                    std::to_string(kModelFileVersion) + ")");
            return;
        }
        for (auto* a = root->FirstAttribute(); a; a = a->Next()) {
            if (std::string(a->Name()) != "version")
                m_diagnostics.error({file, root->GetLineNum()}, kRootTag, "",
                                    std::string("unknown attribute '") + a->Name() + "'");
        }
        for (auto* e = root->FirstChildElement(); e && !m_diagnostics.full();
             e = e->NextSiblingElement()) {
            readElement(*e, file);
        }
    }

private:
    // an included file of a registered format other than handexo's (an .osim)
    const IncludeFormat* foreignFormat(const std::string& path) const {
        if (m_stack.size() < 2) return nullptr;  // the top file is always handexo's
        return m_registry.findIncludeFormat(fs::path(path).extension().string());
    }

    void readForeign(const IncludeFormat& format, const std::string& path) {
        ModelSpec read;
        try {
            read = format.read(path);
        } catch (const InputError& e) {
            for (const Diagnostic& d : e.diagnostics()) m_diagnostics.error(d);
            return;
        }
        // a name used twice is the Model's error, at both places, as for handexo files
        for (std::size_t i = 0; i < read.size(); ++i) m_out.add(read.at(i).clone());
        m_out.warnings.insert(m_out.warnings.end(), read.warnings.begin(), read.warnings.end());
    }

    void readElement(const tinyxml2::XMLElement& e, const std::string& file) {
        const std::string tag = e.Name();
        const SourceLocation where{file, e.GetLineNum()};
        if (tag == kIncludeTag) {
            readInclude(e, where);
            return;
        }
        if (tag == kSetTag) {
            readSet(e, where);
            return;
        }
        const ComponentType* type = m_registry.find(tag);
        if (!type) {
            std::vector<std::string> known = m_registry.tags();
            known.push_back(kIncludeTag);
            known.push_back(kSetTag);
            const std::string guess = closestName(tag, known);
            const char* name = e.Attribute("name");
            m_diagnostics.error(where, tag, name ? name : "",
                                "unknown element <" + tag + ">" +
                                    (guess.empty() ? "" : "; did you mean <" + guess + ">?"));
            return;
        }
        std::unique_ptr<ComponentSpec> spec = type->makeSpec();
        spec->where = where;
        const char* name = e.Attribute("name");
        if (!name || !*name) {
            m_diagnostics.error(where, tag, "", "missing required attribute 'name'");
        } else {
            spec->name = name;
        }
        readAttributes(e, *type->attributes, *spec, tag, spec->name, where, true);
        m_out.add(std::move(spec));
    }

    void readInclude(const tinyxml2::XMLElement& e, const SourceLocation& where) {
        const char* file = e.Attribute("file");
        if (!file || !*file) {
            m_diagnostics.error(where, kIncludeTag, "", "missing required attribute 'file'");
            return;
        }
        for (auto* a = e.FirstAttribute(); a; a = a->Next()) {
            if (std::string(a->Name()) != "file")
                m_diagnostics.error(where, kIncludeTag, "",
                                    std::string("unknown attribute '") + a->Name() + "'");
        }
        fs::path target(file);
        if (target.is_relative()) target = fs::path(where.file).parent_path() / target;
        target = target.lexically_normal();
        if (target.filename().empty() && target.has_parent_path()) target = target.parent_path();
        readFile(target.string(), where);
    }

    // <set parameter="COMPONENT.ATTRIBUTE" value="..."/>: changes a component read above it
    void readSet(const tinyxml2::XMLElement& e, const SourceLocation& where) {
        const char* parameter = e.Attribute("parameter");
        const char* value = e.Attribute("value");
        for (auto* a = e.FirstAttribute(); a; a = a->Next()) {
            const std::string key = a->Name();
            if (key != "parameter" && key != "value")
                m_diagnostics.error(where, kSetTag, "", "unknown attribute '" + key + "'");
        }
        if (!parameter || !value) {
            m_diagnostics.error(where, kSetTag, "",
                                std::string("missing required attribute '") +
                                    (parameter ? "value" : "parameter") + "'");
            return;
        }
        const std::string p = parameter;
        const auto dot = p.find('.');
        if (dot == std::string::npos || dot == 0 || dot + 1 == p.size()) {
            m_diagnostics.error(where, kSetTag, "",
                                "parameter '" + p + "': expected COMPONENT.ATTRIBUTE");
            return;
        }
        const std::string component = p.substr(0, dot), attribute = p.substr(dot + 1);
        ComponentSpec* target = m_out.upd(component);
        if (!target) {
            const std::string guess = closestName(component, m_out.names());
            m_diagnostics.error(where, kSetTag, "",
                                "parameter '" + p + "': no component '" + component +
                                    "' is defined above this line" +
                                    (guess.empty() ? "" : "; did you mean '" + guess + "'?"));
            return;
        }
        try {
            setAttribute(m_registry, *target, attribute, value);
        } catch (const InputError& error) {
            // the value's problem, at the set's own line
            for (const Diagnostic& d : error.diagnostics())
                m_diagnostics.error(where, target->typeName(), target->name,
                                    "<set parameter=\"" + p + "\">: " + d.message);
        }
    }

    // attributes and child elements of a component (hasName) or of one of its children
    void readAttributes(const tinyxml2::XMLElement& e, const AttributeTable& table, Record& record,
                        const std::string& type, const std::string& name,
                        const SourceLocation& where, bool hasName) {
        std::set<std::string> seen;
        for (auto* a = e.FirstAttribute(); a; a = a->Next()) {
            std::string key = a->Name();
            if (hasName && key == "name") continue;
            bool degrees = false;
            const Attribute* attribute = table.find(key);
            if (!attribute && key.size() > 4 && key.compare(key.size() - 4, 4, "_deg") == 0) {
                attribute = table.find(key.substr(0, key.size() - 4));
                degrees = attribute && attribute->acceptsDegrees();
                if (!degrees) attribute = nullptr;
            }
            if (!attribute) {
                std::vector<std::string> known = table.names();
                if (hasName) known.push_back("name");
                const std::string guess = closestName(key, known);
                m_diagnostics.error(where, type, name,
                                    "unknown attribute '" + key + "'" +
                                        (guess.empty() ? "" : "; did you mean '" + guess + "'?"));
                continue;
            }
            if (!seen.insert(attribute->name()).second) {
                m_diagnostics.error(
                    where, type, name,
                    "'" + attribute->name() + "' is given twice (in rad and in deg)");
                continue;
            }
            std::string why;
            if (!attribute->parse(record, a->Value(), degrees, why))
                m_diagnostics.error(where, type, name, key + " " + why);
        }
        for (const auto& attribute : table.attributes()) {
            if (attribute.isRequired() && !seen.count(attribute.name()))
                m_diagnostics.error(where, type, name,
                                    "missing required attribute '" + attribute.name() + "'");
        }
        for (auto* child = e.FirstChildElement(); child; child = child->NextSiblingElement()) {
            const std::string tag = child->Name();
            const ChildList* list = nullptr;
            for (const auto& l : table.childLists())
                if (l.tag == tag) list = &l;
            const SourceLocation childWhere{where.file, child->GetLineNum()};
            if (!list) {
                std::vector<std::string> known;
                for (const auto& l : table.childLists()) known.push_back(l.tag);
                const std::string guess = closestName(tag, known);
                m_diagnostics.error(childWhere, type, name,
                                    "unknown child element <" + tag + ">" +
                                        (guess.empty() ? "" : "; did you mean <" + guess + ">?"));
                continue;
            }
            Record& childRecord = list->append(record);
            childRecord.where = childWhere;
            readAttributes(*child, *list->table, childRecord, type, name, childWhere, false);
        }
    }

    const Registry& m_registry;
    ModelSpec& m_out;
    Diagnostics& m_diagnostics;
    std::vector<fs::path> m_stack;
};

// the list of `lists` that holds element i of `first`'s list (`first` itself unless shared)
const ChildList& holderOf(const std::vector<ChildList>& lists, const ChildList& first,
                          const Record& record, std::size_t i) {
    if (!first.shared) return first;
    for (const auto& l : lists)
        if (l.shared == first.shared && l.holds(record, i)) return l;
    return first;
}

// a shared list is written once, at its first tag, each element under the tag holding it
bool isWrittenEarlier(const std::vector<ChildList>& lists, std::size_t k) {
    for (std::size_t j = 0; j < k; ++j)
        if (lists[k].shared && lists[j].shared == lists[k].shared) return true;
    return false;
}

void writeRecord(tinyxml2::XMLElement& e, const AttributeTable& table, const Record& record) {
    for (const auto& a : table.attributes()) {
        const std::string value = a.format(record);
        if (!a.isRequired() && value == table.defaultText(a)) continue;
        e.SetAttribute(a.name().c_str(), value.c_str());
    }
    const std::vector<ChildList>& lists = table.childLists();
    for (std::size_t k = 0; k < lists.size(); ++k) {
        if (isWrittenEarlier(lists, k)) continue;
        for (std::size_t i = 0; i < lists[k].size(record); ++i) {
            const ChildList& list = holderOf(lists, lists[k], record, i);
            tinyxml2::XMLElement* child = e.InsertNewChildElement(list.tag.c_str());
            writeRecord(*child, *list.table, list.at(record, i));
        }
    }
}

}  // namespace

ModelSpec readModelFile(const std::string& path, const Registry& registry) {
    ModelSpec spec;
    spec.sourceFile = path;
    Diagnostics diagnostics;
    Reader(registry, spec, diagnostics).readFile(path, {});
    diagnostics.throwIfErrors();
    return spec;
}

ModelSpec readModelString(const std::string& xml, const Registry& registry,
                          const std::string& fileName) {
    ModelSpec spec;
    spec.sourceFile = fileName;
    Diagnostics diagnostics;
    Reader(registry, spec, diagnostics).readText(xml, fileName);
    diagnostics.throwIfErrors();
    return spec;
}

std::string writeModelXml(const ModelSpec& spec, const Registry& registry) {
    tinyxml2::XMLDocument doc;
    doc.InsertEndChild(doc.NewDeclaration());
    tinyxml2::XMLElement* root = doc.NewElement(kRootTag);
    root->SetAttribute("version", kModelFileVersion);
    doc.InsertEndChild(root);
    for (std::size_t i = 0; i < spec.size(); ++i) {
        const ComponentSpec& s = spec.at(i);
        tinyxml2::XMLElement* e = root->InsertNewChildElement(s.typeName().c_str());
        e->SetAttribute("name", s.name.c_str());
        writeRecord(*e, *registry.get(s.typeName()).attributes, s);
    }
    tinyxml2::XMLPrinter printer;
    doc.Print(&printer);
    return printer.CStr();
}

void writeModelFile(const ModelSpec& spec, const Registry& registry, const std::string& path) {
    writeFileAtomically(path, writeModelXml(spec, registry));
}

}  // namespace handexo
