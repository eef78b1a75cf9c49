#pragma once
// The inline scripts of report.html, as text: the error recorder that runs first, the animation player,
// and the final marker. A test opens the page in a browser and reads what they leave in the DOM.
namespace sixbar::report {

// Runs first, in <head>: every uncaught error, unhandled rejection and console.error is counted in the
// attribute data-report-errors of <html> and listed in <ul id="report-errors">.
extern const char* const kErrorRecorderScript;

// Reads <script id="animation-data"> and drives the SVGs wing-lateral, wing-cephalad, wing-dorsal and
// generator-A..D; sets data-animation-ready on <html> when it has drawn its first frame.
extern const char* const kAnimationScript;

// Runs last: sets data-report-ready on <html> when the error recorder is in place.
extern const char* const kReadyScript;

}  // namespace sixbar::report
