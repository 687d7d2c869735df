# The report's browser libraries, pinned: each npm package is fetched once from the npm
# registry into PILCO_WEB_CACHE, checked against its published SHA-512, and unpacked into the
# build tree, from where the report embeds its bundle and licence (lib/pilco/report/).
#
#   pilco_web_asset(<var> <package> <version> <sha512-hex> <file in the package>)
# sets <var>_FILE to the unpacked file, <var>_LICENSE to the package's licence and <var>_VERSION.
set(PILCO_WEB_CACHE "${CMAKE_CURRENT_LIST_DIR}/../.cache/web-assets" CACHE PATH
    "Folder for the downloaded npm packages of the report (kept between builds)")
set(PILCO_NPM_REGISTRY "https://registry.npmjs.org" CACHE STRING "The npm registry to fetch from")

function(pilco_web_asset var package version sha512 file)
  set(tarball "${PILCO_WEB_CACHE}/${package}-${version}.tgz")
  if(EXISTS "${tarball}")
    file(SHA512 "${tarball}" have)
  endif()
  if(NOT EXISTS "${tarball}" OR NOT have STREQUAL sha512)
    message(STATUS "Fetching ${package}@${version} for the report")
    file(DOWNLOAD "${PILCO_NPM_REGISTRY}/${package}/-/${package}-${version}.tgz" "${tarball}.part"
         EXPECTED_HASH SHA512=${sha512} STATUS status TLS_VERIFY ON)
    list(GET status 0 code)
    if(NOT code EQUAL 0)
      list(GET status 1 reason)
      file(REMOVE "${tarball}.part")
      message(FATAL_ERROR "Cannot fetch ${package}@${version} from ${PILCO_NPM_REGISTRY} (${reason}). "
                          "The report embeds it; put ${package}-${version}.tgz into ${PILCO_WEB_CACHE} "
                          "or set PILCO_NPM_REGISTRY to a mirror.")
    endif()
    file(RENAME "${tarball}.part" "${tarball}")
  endif()
  set(dir "${CMAKE_BINARY_DIR}/web-assets/${package}-${version}")
  if(NOT EXISTS "${dir}/package/${file}")
    file(REMOVE_RECURSE "${dir}")
    file(ARCHIVE_EXTRACT INPUT "${tarball}" DESTINATION "${dir}")
  endif()
  foreach(required "${file}" LICENSE)
    if(NOT EXISTS "${dir}/package/${required}")
      message(FATAL_ERROR "${package}-${version}.tgz holds no ${required}")
    endif()
  endforeach()
  set(${var}_FILE "${dir}/package/${file}" PARENT_SCOPE)
  set(${var}_LICENSE "${dir}/package/LICENSE" PARENT_SCOPE)
  set(${var}_VERSION "${version}" PARENT_SCOPE)
endfunction()
