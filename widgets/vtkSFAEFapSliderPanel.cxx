#include "vtkSFAEFapSliderPanel.h"

#include <vtkCallbackCommand.h>
#include <vtkCoordinate.h>
#include <vtkObjectFactory.h>
#include <vtkProperty2D.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkSliderRepresentation2D.h>
#include <vtkSliderWidget.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

vtkStandardNewMacro(vtkSFAEFapSliderPanel);

namespace
{
constexpr int kMaxRows = 16;

// The fields of the FAP 1 and FAP 2 records shown on page 1, in row order.
enum class HighLevelField
{
  VisemeSelect1,
  VisemeSelect2,
  VisemeBlend,
  ExpressionSelect1,
  ExpressionIntensity1,
  ExpressionSelect2,
  ExpressionIntensity2
};
constexpr int kHighLevelRows = 7;

struct Binding
{
  int fap = 0; // low-level FAP number, or 1/2 for a record field
  HighLevelField field = HighLevelField::VisemeSelect1;
  double min = 0, max = 1;
};
} // namespace

struct vtkSFAEFapSliderPanel::Internals
{
  vtkSFAEFapSliderPanel* Self = nullptr;
  vtkRenderWindowInteractor* Interactor = nullptr;
  std::vector<vtkSmartPointer<vtkSliderWidget>> Sliders;
  std::vector<Binding> Rows;
  vtkNew<vtkTextActor> PageTitle;
  vtkRenderer* Renderer = nullptr;
  vtkNew<vtkCallbackCommand> Callback;
  vtkNew<vtkCallbackCommand> EndCallback;
  sfae::FapFrame Frame;
  int Page = 2;
  bool Enabled = true;
  double X0 = 0.01, X1 = 0.27;
  bool Updating = false;

  static double rowY(int row) { return 0.90 - row * 0.052; }

  int record(HighLevelField f) const
  {
    const auto& v = Frame.viseme;
    const auto& e = Frame.expression;
    switch (f)
    {
    case HighLevelField::VisemeSelect1:
      return v.select1;
    case HighLevelField::VisemeSelect2:
      return v.select2;
    case HighLevelField::VisemeBlend:
      return v.blend;
    case HighLevelField::ExpressionSelect1:
      return e.select1;
    case HighLevelField::ExpressionIntensity1:
      return e.intensity1;
    case HighLevelField::ExpressionSelect2:
      return e.select2;
    case HighLevelField::ExpressionIntensity2:
      return e.intensity2;
    }
    return 0;
  }

  void setRecord(HighLevelField f, int value)
  {
    auto& v = Frame.viseme;
    auto& e = Frame.expression;
    switch (f)
    {
    case HighLevelField::VisemeSelect1:
      v.select1 = value;
      break;
    case HighLevelField::VisemeSelect2:
      v.select2 = value;
      break;
    case HighLevelField::VisemeBlend:
      v.blend = value;
      break;
    case HighLevelField::ExpressionSelect1:
      e.select1 = value;
      break;
    case HighLevelField::ExpressionIntensity1:
      e.intensity1 = value;
      break;
    case HighLevelField::ExpressionSelect2:
      e.select2 = value;
      break;
    case HighLevelField::ExpressionIntensity2:
      e.intensity2 = value;
      break;
    }
    const bool visemeField = f <= HighLevelField::VisemeBlend;
    Frame.markSent(visemeField ? 1 : 2);
  }

  double value(const Binding& b) const { return b.fap <= 2 ? record(b.field) : Frame[b.fap]; }

  std::string title(const Binding& b) const
  {
    char buf[96];
    if (b.fap > 2)
    {
      std::snprintf(buf, sizeof buf, "%d %s = %.0f", b.fap,
                    std::string(sfae::fap(b.fap).name).c_str(), Frame[b.fap]);
      return buf;
    }
    const int v = record(b.field);
    switch (b.field)
    {
    case HighLevelField::VisemeSelect1:
    case HighLevelField::VisemeSelect2:
      std::snprintf(buf, sizeof buf, "1 viseme %d: %s",
                    b.field == HighLevelField::VisemeSelect1 ? 1 : 2,
                    std::string(sfae::visemeTable()[std::clamp(v, 0, 14)].name).c_str());
      break;
    case HighLevelField::VisemeBlend:
      std::snprintf(buf, sizeof buf, "1 viseme blend = %d/63", v);
      break;
    case HighLevelField::ExpressionSelect1:
    case HighLevelField::ExpressionSelect2:
      std::snprintf(buf, sizeof buf, "2 expression %d: %s",
                    b.field == HighLevelField::ExpressionSelect1 ? 1 : 2,
                    std::string(sfae::expressionTable()[std::clamp(v, 0, 6)].name).c_str());
      break;
    case HighLevelField::ExpressionIntensity1:
    case HighLevelField::ExpressionIntensity2:
      std::snprintf(buf, sizeof buf, "2 expression %d intensity = %d/63",
                    b.field == HighLevelField::ExpressionIntensity1 ? 1 : 2, v);
      break;
    }
    return buf;
  }

  void buildRows()
  {
    Rows.clear();
    if (Page == 1)
    {
      const double maxima[kHighLevelRows] = {14, 14, 63, 6, 63, 6, 63};
      for (int i = 0; i < kHighLevelRows; ++i)
        Rows.push_back({i < 3 ? 1 : 2, HighLevelField(i), 0, maxima[i]});
      return;
    }
    const auto& g = sfae::fapGroupTable()[Page - 1];
    for (int n = g.firstFap; n < g.firstFap + g.count; ++n)
    {
      const auto& f = sfae::fap(n);
      Rows.push_back({n, HighLevelField::VisemeSelect1, f.minValue, f.maxValue});
    }
  }

  vtkSliderRepresentation2D* rep(int row) const
  {
    return vtkSliderRepresentation2D::SafeDownCast(Sliders[row]->GetRepresentation());
  }

  void refreshRow(int row)
  {
    const Binding& b = Rows[row];
    vtkSliderRepresentation2D* r = rep(row);
    const double v = value(b);
    const bool outside = v < b.min || v > b.max;
    Updating = true;
    r->SetMinimumValue(b.min);
    r->SetMaximumValue(b.max);
    r->SetValue(std::clamp(v, b.min, b.max));
    Updating = false;
    r->SetTitleText(title(b).c_str());
    // Out-of-range values are legal (the decoder takes any finite value) but unusual: say so.
    if (outside)
      r->GetTitleProperty()->SetColor(1.0, 0.35, 0.3);
    else
      r->GetTitleProperty()->SetColor(0.92, 0.92, 0.92);
  }

  void layout()
  {
    buildRows();
    for (int row = 0; row < kMaxRows; ++row)
    {
      vtkSliderWidget* w = Sliders[row];
      const bool used = row < int(Rows.size());
      if (used)
      {
        vtkSliderRepresentation2D* r = rep(row);
        r->GetPoint1Coordinate()->SetValue(X0 + 0.01, rowY(row));
        r->GetPoint2Coordinate()->SetValue(X1 - 0.06, rowY(row));
        refreshRow(row);
      }
      if (Interactor) w->SetEnabled(Enabled && used ? 1 : 0);
    }
    const auto& g = sfae::fapGroupTable()[Page - 1];
    char buf[128];
    std::snprintf(buf, sizeof buf, "group %d/10: %s   [PgUp/PgDn]", Page,
                  std::string(g.region).c_str());
    PageTitle->SetInput(buf);
    PageTitle->SetVisibility(Enabled);
    if (Interactor && Interactor->GetRenderWindow()) Interactor->GetRenderWindow()->Render();
  }

  // A slider holds the mouse focus while it is dragged, so the release reaches only the widget:
  // observers of the interactor never see it. The panel passes the widget's end on.
  static void onEndInteraction(vtkObject*, unsigned long, void* clientData, void*)
  {
    static_cast<Internals*>(clientData)->Self->InvokeEvent(vtkCommand::EndInteractionEvent);
  }

  static void onInteraction(vtkObject* caller, unsigned long, void* clientData, void*)
  {
    auto* self = static_cast<Internals*>(clientData);
    if (self->Updating) return;
    for (int row = 0; row < int(self->Rows.size()); ++row)
    {
      if (self->Sliders[row] != caller) continue;
      const Binding& b = self->Rows[row];
      double v = self->rep(row)->GetValue();
      if (b.fap <= 2)
      {
        self->setRecord(b.field, int(std::lround(v)));
        self->rep(row)->SetTitleText(self->title(b).c_str());
      }
      else
      {
        self->Frame.set(b.fap, std::round(v));
        self->rep(row)->SetTitleText(self->title(b).c_str());
        self->rep(row)->GetTitleProperty()->SetColor(0.92, 0.92, 0.92);
      }
      int fapNumber = b.fap;
      self->Self->InvokeEvent(FapChangedEvent, &fapNumber);
      return;
    }
  }
};

vtkSFAEFapSliderPanel::vtkSFAEFapSliderPanel() : Impl(std::make_unique<Internals>())
{
  Impl->Self = this;
  Impl->Callback->SetClientData(Impl.get());
  Impl->Callback->SetCallback(&Internals::onInteraction);
  Impl->EndCallback->SetClientData(Impl.get());
  Impl->EndCallback->SetCallback(&Internals::onEndInteraction);
  for (int row = 0; row < kMaxRows; ++row)
  {
    vtkNew<vtkSliderRepresentation2D> r;
    r->GetPoint1Coordinate()->SetCoordinateSystemToNormalizedViewport();
    r->GetPoint2Coordinate()->SetCoordinateSystemToNormalizedViewport();
    r->SetSliderLength(0.012);
    r->SetSliderWidth(0.022);
    r->SetTubeWidth(0.004);
    r->SetEndCapLength(0.004);
    r->SetEndCapWidth(0.018);
    r->SetTitleHeight(0.018);
    r->SetLabelHeight(0.016);
    r->GetTitleProperty()->BoldOff();
    r->GetTitleProperty()->ShadowOff();
    r->GetLabelProperty()->BoldOff();
    r->GetLabelProperty()->ShadowOff();
    r->GetSliderProperty()->SetColor(0.95, 0.65, 0.35);
    r->GetTubeProperty()->SetColor(0.6, 0.6, 0.65);
    r->GetCapProperty()->SetColor(0.6, 0.6, 0.65);
    r->GetSelectedProperty()->SetColor(1.0, 0.85, 0.4);
    r->SetShowSliderLabel(0); // the value is in the title
    vtkNew<vtkSliderWidget> w;
    w->SetRepresentation(r);
    w->SetAnimationModeToJump(); // a click on the tube jumps there, as users expect
    w->AddObserver(vtkCommand::InteractionEvent, Impl->Callback);
    w->AddObserver(vtkCommand::EndInteractionEvent, Impl->EndCallback);
    Impl->Sliders.push_back(w);
  }
  Impl->PageTitle->GetTextProperty()->SetFontSize(15);
  Impl->PageTitle->GetTextProperty()->SetColor(1.0, 0.85, 0.55);
  Impl->PageTitle->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  Impl->PageTitle->SetPosition(Impl->X0 + 0.005, 0.955);
  Impl->buildRows();
}

vtkSFAEFapSliderPanel::~vtkSFAEFapSliderPanel()
{
  if (Impl->Renderer) Impl->Renderer->RemoveActor2D(Impl->PageTitle);
  for (auto& w : Impl->Sliders)
    w->SetInteractor(nullptr);
}

void vtkSFAEFapSliderPanel::SetInteractor(vtkRenderWindowInteractor* interactor)
{
  Impl->Interactor = interactor;
  for (auto& w : Impl->Sliders)
    w->SetInteractor(interactor);
  if (interactor && interactor->GetRenderWindow())
  {
    Impl->Renderer = interactor->GetRenderWindow()->GetRenderers()->GetFirstRenderer();
    if (Impl->Renderer)
    {
      for (auto& w : Impl->Sliders)
        w->SetCurrentRenderer(Impl->Renderer);
      Impl->Renderer->AddActor2D(Impl->PageTitle);
    }
  }
  Impl->layout();
  this->Modified();
}

void vtkSFAEFapSliderPanel::SetPage(int group)
{
  group = std::clamp(group, 1, sfae::kNumFapGroups);
  if (group == Impl->Page) return;
  Impl->Page = group;
  Impl->layout();
  this->Modified();
  this->InvokeEvent(PageChangedEvent, &group);
}

int vtkSFAEFapSliderPanel::GetPage() const
{
  return Impl->Page;
}
void vtkSFAEFapSliderPanel::NextPage()
{
  this->SetPage(Impl->Page % sfae::kNumFapGroups + 1);
}
void vtkSFAEFapSliderPanel::PreviousPage()
{
  this->SetPage((Impl->Page + sfae::kNumFapGroups - 2) % sfae::kNumFapGroups + 1);
}

void vtkSFAEFapSliderPanel::SetEnabled(bool on)
{
  if (on == Impl->Enabled) return;
  Impl->Enabled = on;
  Impl->layout();
  this->Modified();
}

bool vtkSFAEFapSliderPanel::GetEnabled() const
{
  return Impl->Enabled;
}

void vtkSFAEFapSliderPanel::SetPanelExtent(double x0, double x1)
{
  Impl->X0 = x0;
  Impl->X1 = x1;
  Impl->PageTitle->SetPosition(x0 + 0.005, 0.955);
  Impl->layout();
  this->Modified();
}

const sfae::FapFrame& vtkSFAEFapSliderPanel::GetFrame() const
{
  return Impl->Frame;
}

void vtkSFAEFapSliderPanel::SetFrame(const sfae::FapFrame& frame)
{
  Impl->Frame = frame;
  for (int row = 0; row < int(Impl->Rows.size()); ++row)
    Impl->refreshRow(row);
  this->Modified();
}

void vtkSFAEFapSliderPanel::SetFapValue(int fapNumber, double value)
{
  Impl->Frame.set(fapNumber, value);
  for (int row = 0; row < int(Impl->Rows.size()); ++row)
    if (Impl->Rows[row].fap == fapNumber) Impl->refreshRow(row);
  this->Modified();
}

vtkSliderWidget* vtkSFAEFapSliderPanel::GetSlider(int row) const
{
  return row >= 0 && row < int(Impl->Rows.size()) ? Impl->Sliders[row].Get() : nullptr;
}

int vtkSFAEFapSliderPanel::GetNumberOfSliders() const
{
  return int(Impl->Rows.size());
}

void vtkSFAEFapSliderPanel::GetKnobDisplayPosition(int row, double t, int xy[2]) const
{
  xy[0] = xy[1] = 0;
  if (!Impl->Interactor || row < 0 || row >= int(Impl->Rows.size())) return;
  vtkSliderRepresentation2D* r = Impl->rep(row);
  vtkRenderer* ren = Impl->Renderer;
  double* p1 = r->GetPoint1Coordinate()->GetComputedDoubleDisplayValue(ren);
  const double x1 = p1[0], y = p1[1];
  double* p2 = r->GetPoint2Coordinate()->GetComputedDoubleDisplayValue(ren);
  const double x2 = p2[0];
  int* size = Impl->Interactor->GetRenderWindow()->GetSize();
  // The knob travels between the end caps, offset by half its own length (VTK 9.1 geometry).
  const double len = x2 - x1;
  const double ec = r->GetEndCapLength() * size[0];
  const double sl = r->GetSliderLength() * size[0];
  const double travel = len - 2 * ec - sl;
  xy[0] = int(std::lround(x1 + ec + sl / 2 + t * travel));
  xy[1] = int(std::lround(y));
}

void vtkSFAEFapSliderPanel::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Page: " << Impl->Page << "\n";
  os << indent << "Enabled: " << Impl->Enabled << "\n";
  os << indent << "PanelExtent: " << Impl->X0 << " " << Impl->X1 << "\n";
  os << indent << "Sliders: " << Impl->Rows.size() << "\n";
}
