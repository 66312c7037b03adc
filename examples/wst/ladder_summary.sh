#!/usr/bin/env bash
echo "ladder_summary: (to come) $*"
