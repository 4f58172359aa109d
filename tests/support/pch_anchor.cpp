// The source of kinegen_test_pch, the target that owns the tests' precompiled headers: a static
// library needs one translation unit.
namespace kinegen::test {
int pch_anchor() { return 0; }
}  // namespace kinegen::test
