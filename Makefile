# Every target installs what it needs (tools/setup.sh) and builds in build/ first.
.PHONY: setup build demo test bench soak pictures clean

setup:
	@bash tools/setup.sh

build: setup

demo: setup
	@bash tools/run_demo.sh

test: setup
	@bash tools/run_tests.sh

bench: setup
	@bash tools/run_bench.sh

soak: setup
	@bash tools/run_soak.sh

pictures: setup
	@bash tools/make_pictures.sh

clean:
	rm -rf build
