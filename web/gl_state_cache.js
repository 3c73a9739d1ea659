// The GL state ImGui's OpenGL3 backend reads back every frame (to restore it after drawing the
// panels), kept in the page as it is set, so that glGetIntegerv answers without asking WebGL.
//
// Why: in Chromium, getParameter(VIEWPORT), (SCISSOR_BOX) and the six blend parameters are a
// synchronous round trip to the GPU process, which first runs every command issued before them.
// Those eight reads held each page frame behind the compositor's work on the previous one (in a
// trace, 7 of the frame's 9 getParameter calls waited, 20.7 ms in all): the page's main thread
// spent 20-26 ms a frame through ANGLE over Mesa, 4-5 ms with them answered here (web/README.md).
//
// The page changes these values through the calls below only: ImGui's backend and Kinelab's
// renderer call GL directly. Two other ways exist and the page uses neither: GL function pointers
// from emscripten's get_proc_address (its copies of the original functions), and library_html5's
// canvas-size and fullscreen-strategy functions, which set the viewport themselves. ?selftest
// compares every kept value with WebGL's (WebPage.KeptGlStateIsWebGlState). A value never set yet
// is asked of WebGL, as before. The arguments are recorded as given: the page's calls pass valid
// enums and sizes (an invalid one would leave WebGL's state unchanged, and the browser's console
// would say so).
mergeInto(LibraryManager.library, {
  // The values kept, by name: the one table of their GLenums, for the setters and the check.
  $kinelabKept: {VIEWPORT: 0x0BA2, SCISSOR_BOX: 0x0C10, BLEND_SRC_RGB: 0x80C9, BLEND_DST_RGB: 0x80C8,
                 BLEND_SRC_ALPHA: 0x80CB, BLEND_DST_ALPHA: 0x80CA, BLEND_EQUATION_RGB: 0x8009,
                 BLEND_EQUATION_ALPHA: 0x883D},
  $kinelabGlState: {},  // GLenum -> the ints glGetIntegerv would write, one array each, reused
  $kinelabKeep__deps: ['$kinelabGlState', '$kinelabKept'],
  $kinelabKeep: function(name, count, a, b, c, d) {
    var kept = kinelabGlState[name] || (kinelabGlState[name] = new Int32Array(count));
    kept[0] = a;
    if (count == 4) {
      kept[1] = b;
      kept[2] = c;
      kept[3] = d;
    }
  },

  glViewport__deps: ['$kinelabKeep', '$kinelabKept'],
  glViewport: function(x, y, width, height) {
    GLctx.viewport(x, y, width, height);
    kinelabKeep(kinelabKept.VIEWPORT, 4, x, y, width, height);
  },
  glScissor__deps: ['$kinelabKeep', '$kinelabKept'],
  glScissor: function(x, y, width, height) {
    GLctx.scissor(x, y, width, height);
    kinelabKeep(kinelabKept.SCISSOR_BOX, 4, x, y, width, height);
  },
  $kinelabKeepBlendFunc__deps: ['$kinelabKeep', '$kinelabKept'],
  $kinelabKeepBlendFunc: function(src_rgb, dst_rgb, src_alpha, dst_alpha) {
    kinelabKeep(kinelabKept.BLEND_SRC_RGB, 1, src_rgb);
    kinelabKeep(kinelabKept.BLEND_DST_RGB, 1, dst_rgb);
    kinelabKeep(kinelabKept.BLEND_SRC_ALPHA, 1, src_alpha);
    kinelabKeep(kinelabKept.BLEND_DST_ALPHA, 1, dst_alpha);
  },
  glBlendFunc__deps: ['$kinelabKeepBlendFunc'],
  glBlendFunc: function(src, dst) {
    GLctx.blendFunc(src, dst);
    kinelabKeepBlendFunc(src, dst, src, dst);
  },
  glBlendFuncSeparate__deps: ['$kinelabKeepBlendFunc'],
  glBlendFuncSeparate: function(src_rgb, dst_rgb, src_alpha, dst_alpha) {
    GLctx.blendFuncSeparate(src_rgb, dst_rgb, src_alpha, dst_alpha);
    kinelabKeepBlendFunc(src_rgb, dst_rgb, src_alpha, dst_alpha);
  },
  $kinelabKeepBlendEquation__deps: ['$kinelabKeep', '$kinelabKept'],
  $kinelabKeepBlendEquation: function(rgb, alpha) {
    kinelabKeep(kinelabKept.BLEND_EQUATION_RGB, 1, rgb);
    kinelabKeep(kinelabKept.BLEND_EQUATION_ALPHA, 1, alpha);
  },
  glBlendEquation__deps: ['$kinelabKeepBlendEquation'],
  glBlendEquation: function(mode) {
    GLctx.blendEquation(mode);
    kinelabKeepBlendEquation(mode, mode);
  },
  glBlendEquationSeparate__deps: ['$kinelabKeepBlendEquation'],
  glBlendEquationSeparate: function(rgb, alpha) {
    GLctx.blendEquationSeparate(rgb, alpha);
    kinelabKeepBlendEquation(rgb, alpha);
  },

  glGetIntegerv__deps: ['$emscriptenWebGLGet', '$kinelabGlState'],
  glGetIntegerv: function(name, p) {
    var kept = kinelabGlState[name];
    if (!kept || !p) {  // not kept here, or a null pointer, which emscriptenWebGLGet reports
      emscriptenWebGLGet(name, p, {{{ cDefine('EM_FUNC_SIG_PARAM_I') }}});
      return;
    }
    for (var i = 0; i < kept.length; ++i) HEAP32[(p >> 2) + i] = kept[i];
  },

  // For ?selftest (tests/web/): every kept value against WebGL's own, in one console line.
  kinelab_check_gl_state__deps: ['$kinelabGlState', '$kinelabKept'],
  kinelab_check_gl_state: function() {
    var count = 0, differ = [];
    for (var label in kinelabKept) {
      var kept = kinelabGlState[kinelabKept[label]];
      if (!kept) continue;
      ++count;
      kept = Array.from(kept).join();
      var actual = GLctx.getParameter(kinelabKept[label]);
      actual = typeof actual == 'number' ? String(actual) : Array.from(actual).join();
      if (kept != actual) differ.push(label + ' kept ' + kept + ', WebGL has ' + actual);
    }
    out('gl state kept: ' + count + ' values, ' + (differ.length ? differ.join('; ') : 'as WebGL has them'));
  },
});
