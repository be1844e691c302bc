# pendulard in a container: Debian with the project's Debian dependencies,
# built and tested with the README's commands.  Build from the repo root:
#   docker build -f docker/Dockerfile -t pendulard .
#   docker run -p 8080:8080 pendulard
# (Not exercised in CI: the build machines have no Docker engine.)
FROM debian:bookworm
RUN apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
        build-essential libmicrohttpd-dev libjansson-dev libsqlite3-dev libcmocka-dev \
        libcurl4-openssl-dev curl clang libclang-rt-14-dev valgrind \
    && rm -rf /var/lib/apt/lists/*
WORKDIR /src
COPY . .
RUN make all
EXPOSE 8080
VOLUME /data
CMD ["/src/build/pendulard", "--bind", "0.0.0.0", "--port", "8080", "--cache", "/data/pendular-cache.sqlite"]
