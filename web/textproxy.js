// The on-screen keyboard for ImGui's text fields (issue 12): a real, visually hidden
// <input id="fivebar-text-proxy"> takes the focus while an ImGui field is active, so a phone
// opens its keyboard (inputmode="decimal" for numbers) and paste and IME work. Its text is the
// field's text: the app polls fivebarProxyTake() each frame and puts the value into the active
// field; Enter commits, Esc and blur cancel (src/platform/web_canvas.cpp).
'use strict';
(function () {
  var input = null;
  var pending = { value: null, key: 0 };  // key: 1 Enter, 2 Escape (cancel), 3 Tab
  var open = false;
  function make() {
    input = document.createElement('input');
    input.id = 'fivebar-text-proxy';
    input.type = 'text';
    input.autocomplete = 'off';
    input.spellcheck = false;
    input.setAttribute('autocapitalize', 'off');
    input.setAttribute('autocorrect', 'off');
    input.setAttribute('aria-label', 'value');
    input.className = 'fivebar-proxy';
    document.body.appendChild(input);
    input.addEventListener('input', function () { pending.value = input.value; });
    input.addEventListener('keydown', function (e) {
      if (e.key === 'Enter') pending.key = 1;
      else if (e.key === 'Escape') pending.key = 2;
      else if (e.key === 'Tab') pending.key = 3;
      else return;
      e.preventDefault();
    });
    input.addEventListener('blur', function () {
      if (open && !pending.key) pending.key = 2;  // focus gone elsewhere: the edit is cancelled
      open = false;
    });
  }
  // Focus now (from a touch handler: iOS opens the keyboard only inside a user gesture).
  window.fivebarProxyFocus = function (numeric) {
    if (!input) make();
    input.inputMode = numeric ? 'decimal' : 'text';
    open = true;
    if (document.activeElement !== input) input.focus({ preventScroll: true });
  };
  window.fivebarProxyOpen = function (text, numeric) {
    window.fivebarProxyFocus(numeric);
    input.value = text;
    pending.value = null;
    pending.key = 0;
    input.select();
  };
  window.fivebarProxyClose = function () {
    open = false;
    pending.value = null;
    pending.key = 0;
    if (input && document.activeElement === input) {
      input.blur();
      var c = document.getElementById('canvas');
      if (c) c.focus({ preventScroll: true });
    }
  };
  window.fivebarProxyFocused = function () { return !!input && document.activeElement === input; };
  // The value typed since the last call (null: none) and the key that ends the edit (0: none).
  window.fivebarProxyTake = function () {
    var r = { value: pending.value, key: pending.key };
    pending.value = null;
    pending.key = 0;
    return r;
  };
})();
