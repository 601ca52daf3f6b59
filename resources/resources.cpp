// The presets live in Qt resources (":/plans/*.json", ":/sensors/*.json", ":/icons/northseek.svg"); this
// translation unit exists so the resource library has a home object file.
namespace northseek::resources {
int resourceLibraryAnchor() { return 0; }
} // namespace northseek::resources
