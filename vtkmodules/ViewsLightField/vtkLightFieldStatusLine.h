/**
 * @class   vtkLightFieldStatusLine
 * @brief   a line of text along an edge of the window, wrapped at spaces to
 *          the window's width instead of being cut
 *
 * SetText gives the text; each time it is drawn, it is broken into lines at
 * the spaces so that no line is wider than the viewport less a margin of
 * Margin pixels on each side (a word wider than that has a line of its
 * own). The lines are measured by vtkTextRenderer in the text property's
 * font, so the wrapping follows the font size and the window's DPI.
 *
 * Anchor: the lower left corner of the viewport (lines grow upwards) or the
 * upper left (lines grow downwards), Margin pixels in from both edges.
 */
#ifndef vtkLightFieldStatusLine_h
#define vtkLightFieldStatusLine_h

#include "vlfViewsLightFieldModule.h"
#include "vtkTextActor.h"

#include <string>

class VLFVIEWSLIGHTFIELD_EXPORT vtkLightFieldStatusLine : public vtkTextActor
{
public:
  static vtkLightFieldStatusLine* New();
  vtkTypeMacro(vtkLightFieldStatusLine, vtkTextActor);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The text before wrapping.
   */
  void SetText(const std::string& text);
  const std::string& GetText() const { return this->Text; }
  ///@}

  /**
   * The text as last drawn, with its line breaks.
   */
  const char* GetWrappedText() { return this->GetInput(); }

  ///@{
  /**
   * Where the lines start (default BOTTOM_LEFT).
   */
  enum Anchor
  {
    BOTTOM_LEFT = 0,
    TOP_LEFT
  };
  void SetAnchor(int anchor);
  int GetAnchor() const { return this->AnchorCorner; }
  ///@}

  ///@{
  /**
   * Pixels between the text and the viewport's edges (default 8).
   */
  vtkSetMacro(Margin, int);
  vtkGetMacro(Margin, int);
  ///@}

  /**
   * Breaks the text for a viewport `width` pixels wide at `dpi`.
   */
  std::string Wrap(int width, int dpi);

  int RenderOpaqueGeometry(vtkViewport* viewport) override;

protected:
  vtkLightFieldStatusLine();
  ~vtkLightFieldStatusLine() override = default;

private:
  // Width in pixels of one line of text.
  int WidthOf(const std::string& line, int dpi);

  std::string Text;
  int AnchorCorner = BOTTOM_LEFT;
  int Margin = 8;
  // What the wrapped text was made for.
  std::string WrappedFor;
  int WrappedWidth = -1, WrappedDpi = -1;
};

#endif
