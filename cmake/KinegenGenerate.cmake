# kinegen_generate() — see issue 3
