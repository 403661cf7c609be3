// Screen readers (issue 12): a visually hidden live region (role="status", aria-live="polite")
// that the app fills with what matters when it changes — the classification, a lesson check
// turning true, each refusal message — and a text description of the current state (mode, θ,
// P, det A, det B, torques), which the app updates at most once a second.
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
})();
