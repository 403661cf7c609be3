// The one App of the running program, for the platform's callbacks and exports.
#pragma once

namespace fivebar::ui {
class App;
}

namespace fivebar::platform {
ui::App* currentApp();  // nullptr before the UI is up
}  // namespace fivebar::platform
