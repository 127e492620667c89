# Sourced by scripts/sanitize.sh and scripts/fuzz.sh: configures build-sanitize/, the one build both use (clang,
# -DDUALEYE_SANITIZE=address,undefined, -DDUALEYE_FUZZ=ON; RelWithDebInfo for symbolised stacks at -O2).
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
cmake -S . -B build-sanitize -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang "${launcher[@]}" \
  -DDUALEYE_SANITIZE=address,undefined -DDUALEYE_FUZZ=ON -DDUALEYE_BUILD_BENCH=OFF >/dev/null
