#include "io/tracked/PlusConfig.h"

#include "io/InputError.h"
#include "io/InputFiles.h"
#include "io/MatrixText.h"
#include "io/vtk/VtkErrorGuard.h"

#include <vtkNew.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>

namespace phasecast::io {

std::map<std::string, dmat4> readPlusCoordinateDefinitions(const std::filesystem::path& file) {
    std::error_code ec;
    requireRegularFile(file);
    if (std::filesystem::file_size(file, ec) > (64u << 20)) throw InputError(file, "", "too large for a PLUS configuration");
    vtkNew<vtkXMLDataParser> parser;
    VtkErrorGuard guard(parser);
    parser->SetFileName(file.string().c_str());
    if (!parser->Parse() || guard.failed() || !parser->GetRootElement())
        throw InputError(file, "XML", guard.failed() ? guard.message() : "not well-formed XML");
    vtkXMLDataElement* root = parser->GetRootElement();
    vtkXMLDataElement* defs = root->FindNestedElementWithName("CoordinateDefinitions");
    if (!defs) throw InputError(file, "CoordinateDefinitions", "missing (not a PLUS device-set configuration?)");
    std::map<std::string, dmat4> out;
    for (int i = 0; i < defs->GetNumberOfNestedElements(); ++i) {
        vtkXMLDataElement* t = defs->GetNestedElement(i);
        if (!t->GetName() || std::string(t->GetName()) != "Transform") continue;
        const char* from = t->GetAttribute("From");
        const char* to = t->GetAttribute("To");
        const char* matrix = t->GetAttribute("Matrix");
        const std::string where = "CoordinateDefinitions/Transform[" + std::to_string(i) + "]";
        if (!from || !to || !*from || !*to) throw InputError(file, where, "needs From and To attributes");
        if (!matrix) throw InputError(file, where + "/Matrix", "missing");
        const std::string name = std::string(from) + "To" + to;
        out[name] = parseMatrix4(matrix, file, "CoordinateDefinitions/Transform[" + name + "]/Matrix");
    }
    return out;
}

}  // namespace phasecast::io
