"""Contact sheet and ranking pictures."""

from __future__ import annotations

import cv2

from export.visualize import contact_sheet, rankings


def test_contact_sheet_shows_every_cluster(tiny_dataset, tmp_path):
    out = contact_sheet(tiny_dataset, tmp_path / "sheet.png", clusters=4, states=3)
    sheet = cv2.imread(str(out))
    assert sheet is not None and sheet.shape[0] > 300 and sheet.shape[1] > 900


def test_rankings_write_one_picture_per_state_and_worst_sheet(
    tiny_dataset, exported_weights, tmp_path
):
    out = tmp_path / "pics"
    summary = rankings(exported_weights / "glseqnet.onnx", tiny_dataset, out)
    pngs = sorted(p.name for p in out.glob("c*_state*.png"))
    assert len(pngs) == summary["states"] >= 12
    if summary["misranked_states"]:
        assert (out / "worst.png").is_file()
        assert summary["worst"][0] in pngs
