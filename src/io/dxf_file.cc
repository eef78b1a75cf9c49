#include "io/dxf_file.h"

#include <algorithm>
#include <fstream>
#include <memory>

#include <dxflib/dl_dxf.h>

#include "io/input_error.h"

namespace sixbar::io {

namespace {

// Entities take their colour and line type from their layer.
DL_Attributes on_layer(const std::string& layer) { return DL_Attributes(layer, 256, 0, "BYLAYER", 1.0); }

void write_tables(DL_Dxf& dxf, DL_WriterA& dw, const std::vector<std::string>& layers) {
  dw.sectionTables();
  dxf.writeVPort(dw);
  dw.tableLinetypes(1);
  dxf.writeLinetype(dw, DL_LinetypeData("CONTINUOUS", "Continuous", 0, 0, 0.0));
  dw.tableEnd();
  dw.tableLayers(static_cast<int>(layers.size()) + 1);
  dxf.writeLayer(dw, DL_LayerData("0", 0), DL_Attributes("", 7, 0, "CONTINUOUS", 1.0));
  int color = 1;
  for (const std::string& name : layers) {
    dxf.writeLayer(dw, DL_LayerData(name, 0), DL_Attributes("", color, 0, "CONTINUOUS", 1.0));
    color = color % 6 + 1;  // the six basic AutoCAD colours
  }
  dw.tableEnd();
  dw.tableStyle(1);
  dxf.writeStyle(dw, DL_StyleData("standard", 0, 2.5, 1.0, 0.0, 0, 2.5, "txt", ""));
  dw.tableEnd();
  dxf.writeView(dw);
  dxf.writeUcs(dw);
  dw.tableAppid(1);
  dxf.writeAppid(dw, "ACAD");
  dw.tableEnd();
  dw.sectionEnd();
}

}  // namespace

void write_dxf_file(const std::filesystem::path& path, const DxfDrawing& drawing) {
  auto known = [&](const std::string& layer) {
    if (std::find(drawing.layers.begin(), drawing.layers.end(), layer) == drawing.layers.end())
      throw InputError(path.string() + ": DXF entity on undeclared layer '" + layer + "'");
  };
  for (const auto& l : drawing.lines) known(l.layer);
  for (const auto& a : drawing.arcs) known(a.layer);
  for (const auto& c : drawing.circles) known(c.layer);
  { std::ofstream probe(path); if (!probe) throw InputError(path.string() + ": cannot write file"); }

  DL_Dxf dxf;
  std::unique_ptr<DL_WriterA> dw(dxf.out(path.string().c_str(), DL_Codes::AC1009));
  if (!dw) throw InputError(path.string() + ": cannot write file");
  dxf.writeHeader(*dw);
  dw->sectionEnd();
  write_tables(dxf, *dw, drawing.layers);
  dw->sectionBlocks();
  dw->sectionEnd();
  dw->sectionEntities();
  for (const auto& l : drawing.lines)
    dxf.writeLine(*dw, DL_LineData(l.x1, l.y1, 0, l.x2, l.y2, 0), on_layer(l.layer));
  for (const auto& a : drawing.arcs)
    dxf.writeArc(*dw, DL_ArcData(a.cx, a.cy, 0, a.radius, a.start_degrees, a.end_degrees), on_layer(a.layer));
  for (const auto& c : drawing.circles)
    dxf.writeCircle(*dw, DL_CircleData(c.cx, c.cy, 0, c.radius), on_layer(c.layer));
  dw->sectionEnd();
  dw->dxfEOF();
  dw->close();
}

}  // namespace sixbar::io
