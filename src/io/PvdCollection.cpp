#include "io/PvdCollection.h"

#include "io/AtomicFile.h"
#include "core/NumberText.h"
#include "io/Text.h"

#include "core/Error.h"

#include <vtkNew.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>

#include <algorithm>
#include <charconv>
#include <cstring>
#include <sstream>

namespace tabletsim::io {

namespace {

[[noreturn]] void refuse(const std::filesystem::path& file, const std::string& why) {
    throw Error("collection '" + file.string() + "': " + why);
}

template <class T>
T number(const std::filesystem::path& file, const char* text, const char* what, int index) {
    T value{};
    const char* end = text + std::strlen(text);
    const auto result = std::from_chars(text, end, value);
    if (result.ec != std::errc() || result.ptr != end)
        refuse(file, "DataSet " + std::to_string(index) + " has " + what + "=\"" + text + "\", not a number");
    return value;
}

} // namespace

PvdCollection::PvdCollection(std::filesystem::path pvd) : path_(std::move(pvd)) {}

PvdCollection PvdCollection::load(const std::filesystem::path& pvd) {
    std::error_code ec;
    if (!std::filesystem::exists(pvd, ec)) refuse(pvd, "does not exist");
    // VTK's own parser, so anything ParaView accepts is accepted here too.
    vtkNew<vtkXMLDataParser> parser;
    const std::string name = pvd.string();
    parser->SetFileName(name.c_str());
    if (parser->Parse() != 1 || parser->GetRootElement() == nullptr) refuse(pvd, "not valid XML");
    vtkXMLDataElement* root = parser->GetRootElement();
    const char* type = root->GetAttribute("type");
    if (std::strcmp(root->GetName(), "VTKFile") != 0 || !type || std::strcmp(type, "Collection") != 0)
        refuse(pvd, "not a VTKFile of type Collection");
    vtkXMLDataElement* collection = root->FindNestedElementWithName("Collection");
    if (!collection) refuse(pvd, "has no <Collection> element");

    PvdCollection result(pvd);
    for (int i = 0; i < collection->GetNumberOfNestedElements(); ++i) {
        vtkXMLDataElement* e = collection->GetNestedElement(i);
        if (std::strcmp(e->GetName(), "DataSet") != 0) continue;
        PvdEntry entry;
        const char* file = e->GetAttribute("file");
        if (!file || !*file) refuse(pvd, "DataSet " + std::to_string(i) + " has no file attribute");
        entry.file = file;
        if (const char* t = e->GetAttribute("timestep")) entry.time = number<double>(pvd, t, "timestep", i);
        if (const char* p = e->GetAttribute("part")) entry.part = number<int>(pvd, p, "part", i);
        if (const char* g = e->GetAttribute("group")) entry.group = g;
        result.entries_.push_back(std::move(entry));
    }
    return result;
}

PvdCollection PvdCollection::loadOrCreate(const std::filesystem::path& pvd) {
    std::error_code ec;
    return std::filesystem::exists(pvd, ec) ? load(pvd) : PvdCollection(pvd);
}

void PvdCollection::add(double time, const std::filesystem::path& file, int part, const std::string& group) {
    std::filesystem::path relative = file;
    if (file.is_absolute()) relative = file.lexically_relative(std::filesystem::absolute(path_).parent_path());
    entries_.push_back({time, relative.generic_string(), part, group});
    write();
}

void PvdCollection::dropAfter(double time) {
    std::erase_if(entries_, [time](const PvdEntry& e) { return e.time > time; });
    write();
}

void PvdCollection::write() const {
    std::ostringstream xml;
    xml << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
        << "  <Collection>\n";
    for (const auto& e : entries_)
        xml << "    <DataSet timestep=\"" << exactText(e.time) << "\" group=\"" << xmlEscape(e.group) << "\" part=\""
            << e.part << "\" file=\"" << xmlEscape(e.file) << "\"/>\n";
    xml << "  </Collection>\n</VTKFile>\n";
    writeTextAtomically(path_, xml.str());
}

} // namespace tabletsim::io
