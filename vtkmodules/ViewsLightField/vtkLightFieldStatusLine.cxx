#include "vtkLightFieldStatusLine.h"

#include "vtkObjectFactory.h"
#include "vtkStdString.h"
#include "vtkTextProperty.h"
#include "vtkTextRenderer.h"
#include "vtkViewport.h"
#include "vtkWindow.h"

#include <sstream>

vtkStandardNewMacro(vtkLightFieldStatusLine);

vtkLightFieldStatusLine::vtkLightFieldStatusLine()
{
  this->GetTextProperty()->SetFontSize(14);
  this->GetTextProperty()->SetColor(0.9, 0.9, 0.9);
  this->SetAnchor(BOTTOM_LEFT);
  this->SetDisplayPosition(this->Margin, this->Margin);
}

void vtkLightFieldStatusLine::SetText(const std::string& text)
{
  if (text == this->Text)
  {
    return;
  }
  this->Text = text;
  // Wrapped for the viewport it was last drawn in; as it is before that.
  this->WrappedFor = text;
  this->SetInput(this->WrappedWidth > 0 ? this->Wrap(this->WrappedWidth, this->WrappedDpi).c_str() : text.c_str());
}

void vtkLightFieldStatusLine::SetAnchor(int anchor)
{
  this->AnchorCorner = anchor;
  this->GetTextProperty()->SetJustificationToLeft();
  if (anchor == TOP_LEFT)
  {
    this->GetTextProperty()->SetVerticalJustificationToTop();
  }
  else
  {
    this->GetTextProperty()->SetVerticalJustificationToBottom();
  }
  this->Modified();
}

int vtkLightFieldStatusLine::WidthOf(const std::string& line, int dpi)
{
  int box[4] = { 0, 0, 0, 0 };
  vtkTextRenderer* renderer = vtkTextRenderer::GetInstance();
  if (!renderer || !renderer->GetBoundingBox(this->GetTextProperty(), vtkStdString(line), box, dpi))
  {
    return 0;
  }
  return box[1] - box[0] + 1;
}

std::string vtkLightFieldStatusLine::Wrap(int width, int dpi)
{
  const int room = width - 2 * this->Margin;
  std::istringstream words(this->Text);
  std::string wrapped, line, word;
  while (words >> word)
  {
    const std::string longer = line.empty() ? word : line + " " + word;
    if (!line.empty() && this->WidthOf(longer, dpi) > room)
    {
      wrapped += (wrapped.empty() ? "" : "\n") + line;
      line = word;
    }
    else
    {
      line = longer;
    }
  }
  if (!line.empty())
  {
    wrapped += (wrapped.empty() ? "" : "\n") + line;
  }
  return wrapped;
}

int vtkLightFieldStatusLine::RenderOpaqueGeometry(vtkViewport* viewport)
{
  const int* size = viewport->GetSize();
  const int dpi = viewport->GetVTKWindow() ? viewport->GetVTKWindow()->GetDPI() : 72;
  if (size[0] != this->WrappedWidth || dpi != this->WrappedDpi || this->Text != this->WrappedFor)
  {
    this->WrappedWidth = size[0];
    this->WrappedDpi = dpi;
    this->WrappedFor = this->Text;
    this->SetInput(this->Wrap(size[0], dpi).c_str());
  }
  this->SetDisplayPosition(this->Margin, this->AnchorCorner == TOP_LEFT ? size[1] - this->Margin : this->Margin);
  return this->Superclass::RenderOpaqueGeometry(viewport);
}

void vtkLightFieldStatusLine::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Text: " << this->Text << "\n";
  os << indent << "Anchor: " << (this->AnchorCorner == TOP_LEFT ? "top left" : "bottom left") << "\n";
  os << indent << "Margin: " << this->Margin << "\n";
}
