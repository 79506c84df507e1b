<?xml version="1.0" encoding="UTF-8"?>
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-zoomorph-project">
    <comment>Zoomorph project</comment>
    <comment xml:lang="de">Zoomorph-Projekt</comment>
    <comment xml:lang="zh_CN">Zoomorph 项目</comment>
    <sub-class-of type="application/json"/>
    <glob pattern="*.zoomorph"/>
  </mime-type>
</mime-info>
