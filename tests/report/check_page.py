"""Opens an HTML page from disk in headless Chromium (Debian's chromium and
chromedriver, through Selenium) and checks what a reader would hit: no
console errors, every <img> decoded, and it saves a full-page screenshot.
Usage: check_page.py PAGE.html --screenshot OUT.png [--min-images N]
Exit 0: the page is fine; 1: it is not (what is wrong on stderr); 2: usage."""
import argparse
import os
import sys
import tempfile

from selenium import webdriver
from selenium.webdriver.chrome.service import Service

# Every image decoded, counted in the page itself: complete and with a size.
IMAGES_SCRIPT = """
var imgs = Array.prototype.slice.call(document.images);
return imgs.map(function (i) { return {src: i.src.slice(0, 60), ok: i.complete && i.naturalWidth > 0, w: i.naturalWidth}; });
"""


def browser(profile):
    options = webdriver.ChromeOptions()
    options.binary_location = "/usr/bin/chromium"
    # The flags that keep Chromium off the (closed) network and off a GPU.
    for flag in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync",
                 "--disable-dev-shm-usage", "--user-data-dir=" + profile, "--window-size=1280,900"):
        options.add_argument(flag)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    return webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=options)


def check(page, screenshot, min_images):
    problems = []
    with tempfile.TemporaryDirectory() as profile:
        driver = browser(profile)
        try:
            driver.get("file://" + os.path.abspath(page))
            images = driver.execute_script(IMAGES_SCRIPT)
            bad = [i for i in images if not i["ok"]]
            if bad:
                problems.append("%d of %d images did not decode: %s" % (len(bad), len(images), ", ".join(i["src"] for i in bad[:5])))
            if len(images) < min_images:
                problems.append("%d images, expected at least %d" % (len(images), min_images))
            for entry in driver.get_log("browser"):
                if entry.get("level") in ("SEVERE", "ERROR"):
                    problems.append("console: " + entry.get("message", "")[:200])
            # The whole page, not the window: as tall as the document.
            height = driver.execute_script("return Math.min(document.documentElement.scrollHeight, 12000);")
            driver.set_window_size(1280, max(900, int(height)))
            if screenshot:
                driver.save_screenshot(screenshot)
        finally:
            driver.quit()
    for p in problems:
        print("check_page: %s: %s" % (page, p), file=sys.stderr)
    if not problems:
        print("check_page: %s: %d images decoded, no console errors; screenshot %s" % (page, len(images), screenshot))
    return 1 if problems else 0


if __name__ == "__main__":
    parser = argparse.ArgumentParser()
    parser.add_argument("page")
    parser.add_argument("--screenshot", default="")
    parser.add_argument("--min-images", type=int, default=1)
    args = parser.parse_args()
    sys.exit(check(args.page, args.screenshot, args.min_images))
