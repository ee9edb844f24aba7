<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<!-- A policy learned by oceanrl (`policy.nc`, `*.policy.nc`): CF NetCDF with the weights,
     tile coder, settings and mission. Installed to share/mime/packages. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-oceanrl-policy">
    <comment>oceanrl policy</comment>
    <sub-class-of type="application/x-netcdf"/>
    <generic-icon name="application-x-generic"/>
    <glob pattern="policy.nc" weight="60"/>
    <glob pattern="*.policy.nc" weight="60"/>
  </mime-type>
</mime-info>
