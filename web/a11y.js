// Screen readers (issue 12): a visually hidden live region (role="status", aria-live="polite")
// that the app fills with what matters when it changes — the classification, a lesson check
// turning true, each refusal message — and a text description of the current state (mode, θ,
// P, det A, det B, torques), which the app updates at most once a second.
// The keyboard (issue 12, part 4): the first Tab from the page focuses the canvas. Emscripten's
// GLFW listens for keys on the window and cancels every Tab (so the browser never moves the
// focus itself); this listener runs first, and that Tab only focuses the canvas (the next one
// reaches the first control of the control panel).
'use strict';
(function () {
  function region(id, live) {
    var el = document.getElementById(id);
    if (el) return el;
    el = document.createElement('div');
    el.id = id;
    el.className = 'fivebar-sr';
    if (live) {
      el.setAttribute('role', 'status');
      el.setAttribute('aria-live', 'polite');
    }
    document.body.appendChild(el);
    return el;
  }
  window.fivebarAnnounce = function (text) { region('fivebar-live', true).textContent = text; };
  window.fivebarDescribe = function (text) { region('fivebar-description', false).textContent = text; };
  window.addEventListener('keydown', function (e) {
    if (e.key !== 'Tab' || e.ctrlKey || e.altKey || e.metaKey) return;
    var canvas = document.getElementById('canvas');
    var at = document.activeElement;
    if (!canvas || at === canvas || (at && at.id === 'fivebar-text-proxy')) return;
    e.preventDefault();
    e.stopImmediatePropagation();
    canvas.focus();
  }, true);
})();
