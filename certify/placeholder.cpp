// Placeholder for the certificate checker (issue 5): nothing is certified yet.
namespace grasp::certify {
int placeholder_version() { return 0; }
}  // namespace grasp::certify
