// Planted texts with a character the font lacks (the lint must find each one).
const char* kPlanted = "a ★ for the best run";
// a comment may say ★ freely, quote it ("★") or name files: src/ui/lang/*.json
const char* kAfterComment = "after a /* in a comment: ★";
const char* kEscaped = "escaped: \u2605 and \xE2\x98\x85";
/* a block comment: "★" */ const char* kAfterBlock = R"(raw ★)";
