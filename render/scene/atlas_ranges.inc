// The code points every glyph atlas holds (render/scene/glyph_atlas.cpp), and so the characters
// the panels, the 3-D view and the typesetter can draw; others are drawn as '?' and named in the
// status line. The page's font is subset to these same ranges (app/CMakeLists.txt reads this file).
// Each line: KINELAB_ATLAS_RANGE(first, last).
KINELAB_ATLAS_RANGE(0x0020, 0x007E)  // printable ASCII
KINELAB_ATLAS_RANGE(0x00A0, 0x00FF)  // Latin-1: ° ± · ² ³ µ × ÷
KINELAB_ATLAS_RANGE(0x0391, 0x03A9)  // Greek capitals
KINELAB_ATLAS_RANGE(0x03B1, 0x03C9)  // Greek small letters: θ φ ψ ω
KINELAB_ATLAS_RANGE(0x2010, 0x2027)  // dashes, quotes, bullet, ‖, …
KINELAB_ATLAS_RANGE(0x2030, 0x203A)  // ‰, primes ′ ″ ‴
KINELAB_ATLAS_RANGE(0x2070, 0x209F)  // superscripts and subscripts: ⁰ ¹ ⁿ ₀ ₁ ₂
KINELAB_ATLAS_RANGE(0x2190, 0x21FF)  // arrows: → ⇒ ↔
KINELAB_ATLAS_RANGE(0x2200, 0x22FF)  // mathematical operators: − ≤ ≥ ≈ ≠ ∂ ∑ √ ∞
