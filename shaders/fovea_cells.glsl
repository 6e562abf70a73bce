// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// The cells of a fovea window (src/fovea_inputs.cpp, saccade/fovea.hpp), in integers as on the CPU:
// cell i of a window of `side` pixels from `start` covers start + ⌊i·side/size⌋ … start + ⌊(i+1)·side/size⌋ − 1.
int cell_start(int start, int side, int size, int i) { return start + i * side / size; }
// The middle pixel of cell i.
int cell_middle(int start, int side, int size, int i) {
    return (cell_start(start, side, size, i) + cell_start(start, side, size, i + 1) - 1) / 2;
}
// The cell of a window that holds `pixel`.
int cell_index(int pixel, int start, int side, int size) { return ((pixel - start + 1) * size + side - 1) / side - 1; }
